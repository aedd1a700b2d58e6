#include "visnav/navigation/node_zone_gate.h"

#include <cmath>
#include <cstdio>

namespace visnav::navigation {

NodeZoneGate::NodeZoneGate(std::shared_ptr<Behaviour> inner,
                           std::shared_ptr<const CourseFrame> frame, geometry::RobotPose taughtNode,
                           double radius, NodeZone mode, std::function<bool()> busy)
    : inner_(std::move(inner)),
      frame_(std::move(frame)),
      node_(taughtNode),
      radius_(radius),
      mode_(mode),
      busy_(std::move(busy)) {}

BehaviourOutput NodeZoneGate::step(const BehaviourInput& in) {
  if (!frame_ || !frame_->placed() || (busy_ && busy_())) return inner_->step(in);
  const auto node = frame_->toSession(node_);
  const double d = std::hypot(node.x - in.odometry.x, node.z - in.odometry.z);
  const bool inside = d <= radius_;
  if (inside == (mode_ == NodeZone::ActiveInside)) return inner_->step(in);
  BehaviourOutput o;
  char buf[96];
  std::snprintf(buf, sizeof buf, "passive %s %.1f m of the taught node (%.2f m)",
                inside ? "within" : "until within", radius_, d);
  o.reason = buf;
  return o;
}

}  // namespace visnav::navigation
