#pragma once
// What global servoing sees of one view (sec. 6.3): its augmented features and, optionally, a
// label per feature. Real images leave the labels empty and are matched by descriptor; the
// projected-feature camera labels each feature with the scene point it images, a perfect
// matcher that stands in for SIFT matching in statistical runs (docs/viewgraph.md).

#include <functional>
#include <vector>

#include "visnav/vision/augmented_feature.h"
#include "visnav/vision/matcher.h"

namespace visnav::viewgraph {

struct ViewImage {
  vision::FeatureSet features;
  std::vector<int> labels;  ///< empty, or one per feature
};

/// Matches of `current` (query) against `reference` (train), sorted by query index.
using FeatureMatcher =
    std::function<std::vector<vision::FeatureMatch>(const ViewImage&, const ViewImage&)>;

/// Match by label (both views must carry labels; a view without them matches nothing).
FeatureMatcher labelMatcher();
/// Match by descriptor (vision::Matcher: ratio test, optional cross-check).
FeatureMatcher descriptorMatcher(vision::MatcherSettings settings = {});

/// Epipolar verification of descriptor matches on real images: the ratio test alone lets
/// unrelated views share a handful of chance matches, enough to look "matchable" (>= 5).
struct MatchVerification {
  double thresholdPx = 2.0;  ///< RANSAC's distance to the epipolar line
  int minInliers = 20;       ///< fewer consistent matches: the views share nothing
  /// A smaller share of the ratio-test matches consistent: chance agreement, not shared scene.
  double minInlierShare = 0.5;
};
/// Descriptor matches kept only when a fundamental matrix (RANSAC, OpenCV's fixed seed: the
/// same answer every run) explains at least `minInliers` of them; its inliers are returned.
FeatureMatcher verifiedDescriptorMatcher(vision::MatcherSettings settings = {},
                                         MatchVerification verification = {});

}  // namespace visnav::viewgraph
