#pragma once
// A layer of a taught edge gated by the zone around the edge's target node: within `radius` of
// the node's taught pose through the mission's course frame (course_frame.h). Before the frame
// is placed the layer acts as it is. Two uses (docs/missions.md "The course frame"):
//  - PassiveInside: corridor centering and turn-around near the node. Centering would drive on
//    past it (it is above the taught course and always active), and the bare wall ahead of a
//    node where the route turns is the taught view, not a dead end; the taught course below
//    brings the robot onto the node's pose. `busy` (e.g. a turn begun) keeps the layer acting.
//  - ActiveInside: homing on a mid-route node, which finishes the approach there. Engaged from
//    1.6 m before "corridor z 9" on a view of far features, homing (b) drove the robot 5.6 m
//    back.

#include <functional>
#include <memory>

#include "visnav/geometry/robot_pose.h"
#include "visnav/navigation/behaviour.h"
#include "visnav/navigation/course_frame.h"

namespace visnav::navigation {

enum class NodeZone { ActiveInside, PassiveInside };

class NodeZoneGate final : public Behaviour {
 public:
  NodeZoneGate(std::shared_ptr<Behaviour> inner, std::shared_ptr<const CourseFrame> frame,
               geometry::RobotPose taughtNode, double radius, NodeZone mode,
               std::function<bool()> busy = {});
  std::string name() const override { return inner_->name(); }
  BehaviourOutput step(const BehaviourInput& input) override;
  void reset() override { inner_->reset(); }

 private:
  std::shared_ptr<Behaviour> inner_;
  std::shared_ptr<const CourseFrame> frame_;
  geometry::RobotPose node_;
  double radius_;
  NodeZone mode_;
  std::function<bool()> busy_;
};

}  // namespace visnav::navigation
