#include "visnav/navigation/course_frame.h"

#include <stdexcept>

#include "visnav/geometry/planar_transform.h"

namespace visnav::navigation {

void CourseFrame::place(const geometry::RobotPose& taught, const geometry::RobotPose& now) {
  // session <- taught = now * taught^-1, so toSession(taught) == now.
  sessionFromTaught_ = geometry::composePose(now, geometry::relativePose(taught, {}));
}

geometry::RobotPose CourseFrame::toSession(const geometry::RobotPose& taught) const {
  if (!sessionFromTaught_) throw std::logic_error("course frame: not placed");
  return geometry::composePose(*sessionFromTaught_, taught);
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

}  // namespace visnav::navigation
