#include "visnav/navigation/taught_course.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "visnav/geometry/planar_transform.h"

namespace visnav::navigation {

namespace {

std::string degrees(double rad) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f deg", rad * 180.0 / std::numbers::pi);
  return buf;
}

}  // namespace

TaughtCourse::TaughtCourse(std::optional<geometry::RobotPose> start,
                           std::optional<geometry::RobotPose> target, TaughtCourseSettings settings,
                           std::shared_ptr<CourseFrame> frame)
    : start_(start),
      target_(target),
      s_(settings),
      frame_(frame ? std::move(frame) : std::make_shared<CourseFrame>()) {}

BehaviourOutput TaughtCourse::step(const BehaviourInput& in) {
  BehaviourOutput o;
  o.active = true;
  if (!start_ || !target_) {
    o.twist = {s_.speed, 0.0};
    o.reason = "straight on";
    return o;
  }
  // The target through the frame every step: the frame may be turned or moved meanwhile.
  if (!frame_->placed()) frame_->place(*start_, in.odometry);
  const auto goal = frame_->toSession(geometry::composePose(*target_, {0.0, -s_.standoff, 0.0}));
  const auto g = geometry::relativePose(in.odometry, goal);  // the goal seen from the robot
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
  if (s_.doneAtEnd) {
    o.twist = {};
    o.progress = BehaviourProgress::Done;
    o.reason = s_.standoff > 0.0
                   ? "at the end of the taught course, " + std::to_string(int(s_.standoff * 100)) +
                         " cm before the node"
                   : "at the end of the taught course";
    return o;
  }
  o.reason = "at the end of the taught course: waiting for the view";
  return o;
}

}  // namespace visnav::navigation
