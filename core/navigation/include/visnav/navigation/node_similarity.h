#pragma once
// Similarity of the current view to a node (sec. 3.1, 4.4.4 b): the share of the current view's
// features that find a match in one of the node's reference views of the same camera under
// Lowe's ratio test. A node with several views counts its best view.

#include "visnav/navigation/place.h"
#include "visnav/vision/matcher.h"

namespace visnav::navigation {

/// matches / |current|, in [0, 1]; 0 for an empty current view or a node without a view of
/// `camera`. Views of another extractor kind than `current` are skipped.
double nodeSimilarity(const vision::FeatureSet& current, store::CameraKind camera,
                      const Place& place, const vision::Matcher& matcher);

}  // namespace visnav::navigation
