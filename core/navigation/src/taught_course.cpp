#include "visnav/navigation/taught_course.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace visnav::navigation {

namespace {

/// b expressed in the frame of a (x left, z forward, docs/frames.md).
geometry::RobotPose relative(const geometry::RobotPose& a, const geometry::RobotPose& b) {
  const double dx = b.x - a.x, dz = b.z - a.z, c = std::cos(a.theta), s = std::sin(a.theta);
  return {c * dx - s * dz, s * dx + c * dz, geometry::wrapAngle(b.theta - a.theta)};
}

/// r (in the frame of a) back into a's frame of reference.
geometry::RobotPose compose(const geometry::RobotPose& a, const geometry::RobotPose& r) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  return {a.x + c * r.x + s * r.z, a.z - s * r.x + c * r.z, geometry::wrapAngle(a.theta + r.theta)};
}

std::string degrees(double rad) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f deg", rad * 180.0 / std::numbers::pi);
  return buf;
}

}  // namespace

TaughtCourse::TaughtCourse(std::optional<geometry::RobotPose> start,
                           std::optional<geometry::RobotPose> target, TaughtCourseSettings settings)
    : start_(start), target_(target), s_(settings) {}

BehaviourOutput TaughtCourse::step(const BehaviourInput& in) {
  BehaviourOutput o;
  o.active = true;
  if (!start_ || !target_) {
    o.twist = {s_.speed, 0.0};
    o.reason = "straight on";
    return o;
  }
  if (!goal_) goal_ = compose(in.odometry, relative(*start_, *target_));
  const auto g = relative(in.odometry, *goal_);  // the goal seen from the robot
  const double distance = std::hypot(g.x, g.z);
  const auto turn = [&](double error) {
    return std::clamp(s_.headingGain * error, -s_.turnRate, s_.turnRate);
  };
  if (distance > s_.arriveDistance) {
    const double bearing = std::atan2(g.x, g.z);  // + left
    if (std::abs(bearing) > s_.turnInPlace) {
      o.twist = {0.0, turn(bearing)};
      o.reason = "turning to the taught course, " + degrees(bearing) + " to go";
    } else {
      o.twist = {s_.speed * std::min(1.0, distance / 0.5 + 0.2), turn(bearing)};
      o.reason = "on the taught course, " + std::to_string(int(distance * 100)) + " cm to go";
    }
    return o;
  }
  if (std::abs(g.theta) > s_.headingTolerance) {
    o.twist = {0.0, turn(g.theta)};
    o.reason = "turning to the taught heading, " + degrees(g.theta) + " to go";
    return o;
  }
  o.reason = "at the end of the taught course: waiting for the view";
  return o;
}

}  // namespace visnav::navigation
