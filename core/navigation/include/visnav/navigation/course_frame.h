#pragma once
// Where the teach session's odometry frame lies in this session's, kept for one mission run
// (docs/missions.md "The course frame"). The taught course of every edge drives to its target's
// taught pose placed through it, so an edge that ended short of its node (localization ended it
// early, or homing was not engaged) does not shift the next edge: the next course still ends at
// its taught target. It is placed at the first taught edge's start, and placed again where homing
// arrives at a node or door passing goes through a door node's doorway, which removes the error
// of the first placement (the robot's start offset) and the odometry drift gathered so far. The
// taught poses are only relative geometry: two sessions' odometry frames need not agree.

#include <memory>
#include <optional>

#include "visnav/geometry/robot_pose.h"
#include "visnav/navigation/behaviour.h"

namespace visnav::navigation {

class CourseFrame {
 public:
  bool placed() const { return sessionFromTaught_.has_value(); }
  /// The robot, at `now` in this session's odometry, stands at the taught pose `taught`.
  void place(const geometry::RobotPose& taught, const geometry::RobotPose& now);
  /// A taught pose in this session's odometry; requires placed().
  geometry::RobotPose toSession(const geometry::RobotPose& taught) const;
  /// A pose of this session's odometry in the taught frame; requires placed().
  geometry::RobotPose toTaught(const geometry::RobotPose& session) const;
  void clear() { sessionFromTaught_.reset(); }

 private:
  std::optional<geometry::RobotPose> sessionFromTaught_;  ///< the taught origin, in this session
};

/// Wraps the layer that arrives at a node (homing): when it first reports Done, the robot is at
/// the node's taught pose and the frame is placed there.
class PlaceFrameOnArrival final : public Behaviour {
 public:
  PlaceFrameOnArrival(std::shared_ptr<Behaviour> inner, std::shared_ptr<CourseFrame> frame,
                      geometry::RobotPose taughtNode);
  std::string name() const override { return inner_->name(); }
  BehaviourOutput step(const BehaviourInput& input) override;
  void reset() override;

 private:
  std::shared_ptr<Behaviour> inner_;
  std::shared_ptr<CourseFrame> frame_;
  geometry::RobotPose node_;
  bool placedHere_ = false;
};

class DoorPassing;

/// Wraps door passing on an edge to a door node: when it first reports Done, the door node's
/// taught position is placed on the door centre door passing measured (door_passing.h door()),
/// the frame's rotation kept (a door seen ahead gives its normal only as well as the line of
/// sight). A door node is taught in its doorway, centred (docs/missions.md "The course frame").
class PlaceFrameThroughDoor final : public Behaviour {
 public:
  PlaceFrameThroughDoor(std::shared_ptr<DoorPassing> inner, std::shared_ptr<CourseFrame> frame,
                        geometry::RobotPose taughtDoor);
  std::string name() const override;
  BehaviourOutput step(const BehaviourInput& input) override;
  void reset() override;

 private:
  std::shared_ptr<DoorPassing> inner_;
  std::shared_ptr<CourseFrame> frame_;
  geometry::RobotPose door_;
  bool placedHere_ = false;
};

}  // namespace visnav::navigation
