#pragma once
// The views of one node for showing them (map view's details pane): every view, also when its
// feature blob fails its check, with the failure instead of the features. Images are not
// loaded; ViewRepository::image(viewId) reads one when it is shown.

#include <cstdint>
#include <string>
#include <vector>

#include "visnav/store/view_records.h"

namespace visnav::store {

class Database;

struct NodeView {
  ViewRecord view;             ///< without image; features when they passed the check
  std::string featureProblem;  ///< the FeatureBlobError's message when they did not, else ""
};

/// By view id. An unknown node gives no views.
std::vector<NodeView> viewsOfNodeForDisplay(const Database& db, std::int64_t nodeId);

}  // namespace visnav::store
