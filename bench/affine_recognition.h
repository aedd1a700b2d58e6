#pragma once
// A stand-in for SIFT's limited viewpoint invariance on the projected-feature camera (sec. 6.5:
// "the simulated recognition rate of SIFT features drops ... with change in viewpoint"). Each
// feature's descriptor holds the shape of its local affine image (the image of a small disc of
// its surface, normalised to unit area and to the keypoint's orientation) and the feature's own
// tolerance. A pair of views matches a feature only when the transition tilt between its two
// shapes (Morel and Yu's measure of the affine change between two views) is within that
// tolerance. Identity comes from the labels, so matching is fast and has no false matches.

#include <cstdint>
#include <vector>

#include "visnav/sim/projected_feature_camera.h"
#include "visnav/viewgraph/view_image.h"

namespace visnav::bench {

struct AffineRecognition {
  /// Per scene feature (indexed by its id): the largest transition tilt it is still recognised
  /// across, drawn uniformly from [minTilt, maxTilt].
  std::vector<float> tolerance;
};

AffineRecognition affineRecognition(const sim::FeatureScene& scene, double minTilt, double maxTilt,
                                    std::uint64_t seed);

/// The projected view with descriptors (3 shape entries and the tolerance per feature).
viewgraph::ViewImage recognitionImage(const sim::ProjectedView& view,
                                      const sim::FeatureScene& scene,
                                      const AffineRecognition& recognition,
                                      const geometry::CameraIntrinsics& camera,
                                      const Eigen::Isometry3d& wMc);

/// The transition tilt between two features' shape entries (>= 1).
double transitionTilt(const float* a, const float* b);

/// Label matches whose transition tilt is within the feature's tolerance. `labels` bounds the
/// labels (the scene's feature count).
viewgraph::FeatureMatcher affineRecognitionMatcher(int labels);

}  // namespace visnav::bench
