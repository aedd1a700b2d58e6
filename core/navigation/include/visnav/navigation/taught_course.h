#pragma once
// The lowest layer of a taught edge: straight on at a set speed along the course the operator
// drove, by odometry alone. Each step it places the edge's target's taught pose in this
// session's odometry through the mission's course frame (course_frame.h; a frame not yet placed
// is placed with the robot at the start node's taught pose; a frame turned or moved meanwhile
// moves the target with it), steers there, then turns to the
// target's taught heading and holds still, waiting for the layers above (homing on the target's
// view) or for localization to end the edge; with a standoff it ends that far short of the
// target and reports Done there. Without taught poses it is plain constant velocity (sec. 3.1).

#include <memory>
#include <optional>

#include "visnav/geometry/robot_pose.h"
#include "visnav/navigation/behaviour.h"
#include "visnav/navigation/course_frame.h"

namespace visnav::navigation {

struct TaughtCourseSettings {
  double speed = 0.3;              ///< m/s
  double turnRate = 0.5;           ///< rad/s, the largest turn rate it commands
  double headingGain = 1.5;        ///< 1/s
  double turnInPlace = 0.5;        ///< rad of bearing error above which it turns on the spot
  double arriveDistance = 0.1;     ///< m from the target position: turn to its heading
  double headingTolerance = 0.05;  ///< rad: at the target heading
  /// m before the target along its taught heading where the course ends (a docking node: the
  /// final docking starts from there, inside its basin); 0 = at the target.
  double standoff = 0.0;
  /// At the end of the course (position and heading) report Done, ending the edge by odometry
  /// (with a standoff: the final homing takes over; nothing else would end the edge there).
  bool doneAtEnd = false;
};

class TaughtCourse final : public Behaviour {
 public:
  /// `start`, `target`: the edge's nodes' taught odometry poses; nullopt: straight on.
  /// `frame`: the mission's course frame, shared by its edges; null: one of its own.
  TaughtCourse(std::optional<geometry::RobotPose> start, std::optional<geometry::RobotPose> target,
               TaughtCourseSettings settings = {}, std::shared_ptr<CourseFrame> frame = nullptr);
  std::string name() const override { return "constant velocity"; }
  BehaviourOutput step(const BehaviourInput& input) override;

 private:
  std::optional<geometry::RobotPose> start_, target_;
  TaughtCourseSettings s_;
  std::shared_ptr<CourseFrame> frame_;
};

}  // namespace visnav::navigation
