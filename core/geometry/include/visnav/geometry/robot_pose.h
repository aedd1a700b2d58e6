#pragma once
// Planar robot state in the thesis's frame (sec. 2.5): floor plane x-z, y up, heading theta
// measured from the world z axis towards the world x axis (positive about +y). See docs/frames.md.

#include <Eigen/Geometry>

namespace visnav::geometry {

/// Pose of the robot frame R in the world frame W (wMr), planar.
struct RobotPose {
  double x = 0.0;      ///< metres
  double z = 0.0;      ///< metres
  double theta = 0.0;  ///< radians, wrapped to (-pi, pi]
};

/// Translational velocity v along the robot's z axis and rotational velocity omega about +y.
struct Twist2D {
  double v = 0.0;      ///< m/s
  double omega = 0.0;  ///< rad/s
};

/// Wrap an angle to (-pi, pi].
double wrapAngle(double a);

/// The 3D pose wMr of a planar robot pose (robot origin on the floor).
Eigen::Isometry3d toIsometry(const RobotPose& wMr);

/// Distance between the positions of two poses (metres).
double distance(const RobotPose& a, const RobotPose& b);

}  // namespace visnav::geometry
