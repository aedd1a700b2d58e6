#include "visnav/geometry/robot_pose.h"

#include <cmath>
#include <numbers>

namespace visnav::geometry {

double wrapAngle(double a) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  a = std::fmod(a + std::numbers::pi, kTwoPi);
  if (a <= 0.0) a += kTwoPi;
  return a - std::numbers::pi;
}

Eigen::Isometry3d toIsometry(const RobotPose& wMr) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() = Eigen::AngleAxisd(wMr.theta, Eigen::Vector3d::UnitY()).toRotationMatrix();
  m.translation() = Eigen::Vector3d(wMr.x, 0.0, wMr.z);
  return m;
}

double distance(const RobotPose& a, const RobotPose& b) { return std::hypot(a.x - b.x, a.z - b.z); }

}  // namespace visnav::geometry
