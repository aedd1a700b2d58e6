#pragma once
// The motion between the reference and the current virtual camera from the essential matrix of
// the matched points (five-point RANSAC, then the cheirality test), for scenes whose features lie
// on several planes, where one homography (tables 4.2/4.3, step 1) explains only one of them.
// The virtual cameras of a robot on the floor differ by a yaw and a translation in the floor
// plane, so the rotation is projected onto the yaw about the plane's up axis.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "visnav/navigation/homing_controller.h"

namespace visnav::navigation {

struct EpipolarMotion {
  bool valid = false;
  std::string reason;
  int inliers = 0;
  std::vector<int> inlierIndex;                            ///< into the pairs
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< cRr, the yaw only
  double yaw = 0.0;  ///< rad about the up axis of the virtual plane
  /// Unit translation: X_cur = R X_ref + t (the reference origin in the current frame).
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};

/// `pairs` in normalised coordinates (x / z, y / z on the virtual plane); `thresholdPx` at
/// `focal` px (the homography's RANSAC threshold).
EpipolarMotion epipolarMotion(const std::vector<HomingPair>& pairs, VirtualPlaneKind plane,
                              double focal, double thresholdPx);

}  // namespace visnav::navigation
