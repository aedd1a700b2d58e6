#pragma once
// Planar poses seen from one another (docs/frames.md: x left, z forward, theta about +y).

#include "visnav/geometry/robot_pose.h"

namespace visnav::geometry {

/// b expressed in the frame of a (aMb from wMa and wMb).
RobotPose relativePose(const RobotPose& a, const RobotPose& b);

/// r, given in the frame of a, back in a's frame of reference (wMa * aMr); inverse of
/// relativePose: composePose(a, relativePose(a, b)) == b.
RobotPose composePose(const RobotPose& a, const RobotPose& r);

}  // namespace visnav::geometry
