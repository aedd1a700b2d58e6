#include "visnav/navigation/course_frame.h"

#include <stdexcept>

#include "visnav/geometry/planar_transform.h"
#include "visnav/navigation/door_passing.h"

namespace visnav::navigation {

void CourseFrame::place(const geometry::RobotPose& taught, const geometry::RobotPose& now) {
  // session <- taught = now * taught^-1, so toSession(taught) == now.
  sessionFromTaught_ = geometry::composePose(now, geometry::relativePose(taught, {}));
}

geometry::RobotPose CourseFrame::toSession(const geometry::RobotPose& taught) const {
  if (!sessionFromTaught_) throw std::logic_error("course frame: not placed");
  return geometry::composePose(*sessionFromTaught_, taught);
}

geometry::RobotPose CourseFrame::toTaught(const geometry::RobotPose& session) const {
  if (!sessionFromTaught_) throw std::logic_error("course frame: not placed");
  return geometry::relativePose(*sessionFromTaught_, session);
}

PlaceFrameOnArrival::PlaceFrameOnArrival(std::shared_ptr<Behaviour> inner,
                                         std::shared_ptr<CourseFrame> frame,
                                         geometry::RobotPose taughtNode)
    : inner_(std::move(inner)), frame_(std::move(frame)), node_(taughtNode) {}

BehaviourOutput PlaceFrameOnArrival::step(const BehaviourInput& input) {
  auto out = inner_->step(input);
  if (out.progress == BehaviourProgress::Done && !placedHere_) {
    frame_->place(node_, input.odometry);
    placedHere_ = true;
  }
  return out;
}

void PlaceFrameOnArrival::reset() {
  inner_->reset();
  placedHere_ = false;
}

PlaceFrameThroughDoor::PlaceFrameThroughDoor(std::shared_ptr<DoorPassing> inner,
                                             std::shared_ptr<CourseFrame> frame,
                                             geometry::RobotPose taughtDoor)
    : inner_(std::move(inner)), frame_(std::move(frame)), door_(taughtDoor) {}

std::string PlaceFrameThroughDoor::name() const {
  return inner_->name();
}

BehaviourOutput PlaceFrameThroughDoor::step(const BehaviourInput& input) {
  auto out = inner_->step(input);
  if (out.progress != BehaviourProgress::Done || placedHere_) return out;
  placedHere_ = true;
  const auto seen = inner_->door();
  if (!seen) return out;
  // The door's centre is measured; its normal only as well as the line of sight it was passed
  // along. So the door node's taught position moves to the centre, and the frame keeps its
  // rotation (oriented at the start by omni_heading.h), unless it has none yet.
  geometry::RobotPose now = *seen;
  if (frame_->placed()) now.theta = frame_->toSession(door_).theta;
  frame_->place(door_, now);
  return out;
}

void PlaceFrameThroughDoor::reset() {
  inner_->reset();
  placedHere_ = false;
}

}  // namespace visnav::navigation
