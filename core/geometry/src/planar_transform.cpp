#include "visnav/geometry/planar_transform.h"

#include <cmath>

namespace visnav::geometry {

RobotPose relativePose(const RobotPose& a, const RobotPose& b) {
  const double dx = b.x - a.x, dz = b.z - a.z, c = std::cos(a.theta), s = std::sin(a.theta);
  return {c * dx - s * dz, s * dx + c * dz, wrapAngle(b.theta - a.theta)};
}

RobotPose composePose(const RobotPose& a, const RobotPose& r) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  return {a.x + c * r.x + s * r.z, a.z - s * r.x + c * r.z, wrapAngle(a.theta + r.theta)};
}

}  // namespace visnav::geometry
