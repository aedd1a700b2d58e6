#pragma once
// Differential-drive kinematics: velocity motion model (eq. 2.25) with wheel-speed and
// wheel-acceleration limits.

#include "visnav/geometry/robot_pose.h"

namespace visnav::sim {

struct WheelLimits {
  double wheelBase = 0.33;     ///< m
  double maxWheelSpeed = 0.6;  ///< m/s
  double maxWheelAccel = 1.0;  ///< m/s^2
};

class DiffDriveModel {
 public:
  explicit DiffDriveModel(WheelLimits limits = {}) : limits_(limits) {}

  /// The twist the wheels can follow: wheel speeds scaled down together (keeping the
  /// curvature) to the speed limit, then moved towards that by at most maxWheelAccel * dt.
  geometry::Twist2D limitedTwist(const geometry::Twist2D& cmd, double dt) const;
  /// Apply limitedTwist, remember it as the current twist, and return it.
  geometry::Twist2D update(const geometry::Twist2D& cmd, double dt);
  /// eq. 2.25, exact on arcs: integrate the pose along a constant twist for dt.
  static geometry::RobotPose integrate(const geometry::RobotPose& p, const geometry::Twist2D& t,
                                       double dt);

  const geometry::Twist2D& twist() const { return twist_; }
  void halt() { twist_ = {}; }
  const WheelLimits& limits() const { return limits_; }

 private:
  WheelLimits limits_;
  geometry::Twist2D twist_;
};

}  // namespace visnav::sim
