#include "visnav/navigation/node_similarity.h"

#include <algorithm>

namespace visnav::navigation {

double nodeSimilarity(const vision::FeatureSet& current, store::CameraKind camera,
                      const Place& place, const vision::Matcher& matcher) {
  if (current.empty()) return 0.0;
  std::size_t best = 0;
  for (const auto& view : place.views) {
    if (view.camera != camera || view.features.kind != current.kind || view.features.empty())
      continue;
    best = std::max(best, matcher.match(current, view.features).size());
  }
  // sec. 3.1: share of the current view's features in agreement with the reference view
  return static_cast<double>(best) / static_cast<double>(current.size());
}

}  // namespace visnav::navigation
