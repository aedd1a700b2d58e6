#include "visnav/navigation/corridor_frame_alignment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "visnav/navigation/corridor_centering.h"
#include "visnav/navigation/course_frame.h"
#include "visnav/vision/perception_pipeline.h"

namespace visnav::navigation {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

CorridorFrameAlignment::CorridorFrameAlignment(std::shared_ptr<CorridorCentering> inner,
                                               std::shared_ptr<CourseFrame> frame,
                                               geometry::RobotPose from, geometry::RobotPose to,
                                               CorridorFrameAlignmentSettings settings)
    : inner_(std::move(inner)),
      frame_(std::move(frame)),
      from_(from),
      to_(to),
      settings_(settings) {}

std::string CorridorFrameAlignment::name() const {
  return inner_->name();
}

void CorridorFrameAlignment::reset() {
  inner_->reset();
  lastFrame_ = 0;
  lastSpeed_.reset();
  steadySince_ = 0.0;
  firstWidths_.clear();
  width_.reset();
  last_.reset();
  note_.clear();
  used_ = 0;
}

std::optional<CorridorReading> CorridorFrameAlignment::read(const BehaviourInput& in) const {
  const auto& s = settings_;
  const auto& l = inner_->left();
  const auto& r = inner_->right();
  if (!l.valid || !r.valid || inner_->leftAge() != 0 || inner_->rightAge() != 0) return {};
  const double v = std::abs(in.velocity.v);
  if (v < s.minSpeed || std::abs(in.velocity.omega) > s.maxTurnRate) return {};
  if (std::abs(l.headingRad) > s.maxHeadingDeg * kDeg ||
      std::abs(r.headingRad) > s.maxHeadingDeg * kDeg ||
      std::abs(l.headingRad + r.headingRad) > s.maxDisagreementDeg * kDeg)
    return {};
  // A = v cos(psi) / d per side (corridor_centering.h), so d = v cos(psi) / A.
  const double dl = v * std::cos(l.headingRad) / l.nearness;
  const double dr = v * std::cos(r.headingRad) / r.nearness;
  CorridorReading m;
  m.width = dl + dr;
  if (!std::isfinite(m.width) || m.width < s.minWidth || m.width > s.maxWidth) return {};
  m.headingRad = 0.5 * (l.headingRad - r.headingRad);  // + = towards the left wall
  m.offset = 0.5 * (dr - dl);                          // + = left of the centre line
  return m;
}

BehaviourOutput CorridorFrameAlignment::step(const BehaviourInput& in) {
  auto out = inner_->step(in);
  if (in.perception && in.perception->number != lastFrame_) {
    lastFrame_ = in.perception->number;
    align(in);
  }
  // On a corridor edge the taught course, aligned with the corridor, lies below this layer:
  // with nothing to balance (a side without flow, or the sides disagreeing at a doorway) the
  // course drives, not a held heading (seed 1005: "straight on" with no flow on the right
  // kept -9 deg for 10 s into the right wall).
  if (frame_ && frame_->placed() && !inner_->balancing()) {
    out.active = false;
    out.reason = "passive, the course drives: " + out.reason;
  }
  out.reason += note_;  // the last alignment, until the next
  return out;
}

void CorridorFrameAlignment::align(const BehaviourInput& in) {
  // The flow spans a baseline of past frames: while the speed changes it does not match the
  // measured speed, and the distances are wrong (1.0 and 4.0 m for 0.6 and 1.8 m, starting).
  if (!lastSpeed_ || std::abs(in.velocity.v - *lastSpeed_) > settings_.steadySpeedChange)
    steadySince_ = in.time;
  lastSpeed_ = in.velocity.v;
  if (!frame_ || !frame_->placed() || in.time - steadySince_ < settings_.steadySeconds) return;
  const auto m = read(in);
  if (!m) return;
  if (!width_) {  // the running width starts as the median of the first readings
    firstWidths_.push_back(m->width);
    if (int(firstWidths_.size()) < settings_.widthSeedReadings) return;
    std::nth_element(firstWidths_.begin(), firstWidths_.begin() + firstWidths_.size() / 2,
                     firstWidths_.end());
    width_ = firstWidths_[firstWidths_.size() / 2];
  }
  if (std::abs(m->width - *width_) > settings_.maxWidthChange * *width_)
    return;  // a doorway or a recess on one side, not the corridor's walls
  width_ = 0.9 * *width_ + 0.1 * m->width;
  // The taught centre line: from the start node to the target, heading along it; its left
  // normal is the robot's x axis at that heading (docs/frames.md: x left).
  const double axis = std::atan2(to_.x - from_.x, to_.z - from_.z);
  const double nx = std::cos(axis), nz = -std::sin(axis);
  const auto now = frame_->toTaught(in.odometry);
  const double offsetNow = (now.x - from_.x) * nx + (now.z - from_.z) * nz;
  const double g = settings_.gain;
  geometry::RobotPose taught = now;
  taught.theta = now.theta + g * geometry::wrapAngle(axis + m->headingRad - now.theta);
  const double shift = g * (m->offset - offsetNow);
  taught.x += shift * nx;
  taught.z += shift * nz;
  frame_->place(taught, in.odometry);
  last_ = m;
  ++used_;
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "; frame on the corridor: offset %+.2f m (walls %+.2f), heading %+.1f deg (walls "
                "%+.1f), width %.2f m",
                offsetNow, m->offset,
                geometry::wrapAngle(now.theta - axis) * 180 / std::numbers::pi,
                m->headingRad * 180 / std::numbers::pi, m->width);
  note_ = buf;
}

}  // namespace visnav::navigation
