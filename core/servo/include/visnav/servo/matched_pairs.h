#pragma once
// The matched subset of sec. 6.1: the reference moments are recomputed from the reference
// features that are matched in the current image, so every moment compares like with like.

#include <Eigen/Core>
#include <vector>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/vision/augmented_feature.h"
#include "visnav/vision/matcher.h"

namespace visnav::servo {

/// For every usable match (query = current feature, train = reference feature): both points in
/// centred pixel coordinates (origin at the principal point, u right, v down), both scales
/// sigma (px) and the wrapped orientation change phi_cur - phi_ref (degrees, OpenCV's
/// clockwise-positive angle, vision::orientationChanges).
struct MatchedPairs {
  std::vector<Eigen::Vector2d> current;
  std::vector<Eigen::Vector2d> reference;
  std::vector<double> currentSigma;
  std::vector<double> referenceSigma;
  std::vector<double> orientationChangeDeg;

  std::size_t size() const { return current.size(); }
  bool empty() const { return current.empty(); }
};

/// Pairs of `matches`; a match with an index out of range or a non-finite attribute is
/// skipped (never NaN downstream).
MatchedPairs matchedPairs(const vision::FeatureSet& current, const vision::FeatureSet& reference,
                          const std::vector<vision::FeatureMatch>& matches,
                          const geometry::CameraIntrinsics& camera);

}  // namespace visnav::servo
