#include "scripted_drive.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "visnav/geometry/planar_transform.h"

namespace visnav::app {

using route::commandedHeading;

bool ScriptedDrive::step(const engine::CycleContext& c) {
  if (leg_ >= legs_.size()) return true;
  const double t = hardware::toSeconds(c.now);
  if (!legStart_) legStart_ = t;
  const auto gt = truth_();
  if (!heading_) heading_ = gt.pose.theta;
  if (!collisions_) collisions_ = gt.collisions;
  const auto& leg = legs_[leg_];
  if (!waiting_) {
    if (teach_ && gt.collisions > *collisions_) {
      char where[64];
      std::snprintf(where, sizeof where, " at x %.2f z %.2f", gt.pose.x, gt.pose.z);
      error = "scripted drive" +
              (leg.capture ? " to waypoint '" + leg.capture->name + "'" : std::string()) +
              ": the robot hit something" + where;
      eng_.post(engine::TeleopTwist{{0.0, 0.0}});
      return false;
    }
    engine::DriveScript s{leg.drive};
    // Heading error against the commanded course, corrected at up to 0.4 rad/s.
    const double error = geometry::wrapAngle(
        *heading_ + commandedHeading(leg.drive, t - *legStart_) - gt.pose.theta);
    const double correction = std::clamp(1.5 * error, -0.4, 0.4);
    if (auto seg = s.at(t - *legStart_)) {
      eng_.post(engine::TeleopTwist{{seg->twist.v, seg->twist.omega + correction}});
      if (seg->panRate != 0.0 || seg->tiltRate != 0.0)
        eng_.post(engine::PanTiltRates{seg->panRate, seg->tiltRate});
      return false;
    }
    // Settle on the course before the capture (then the dead-man stops the base).
    if (t - *legStart_ < s.duration() + 1.5) {
      if (std::abs(error) > 0.005) eng_.post(engine::TeleopTwist{{0.0, correction}});
      return false;
    }
    if (!leg.capture || !teach_) return nextLeg();
    captureId_ = teach_->requestCapture(*leg.capture);
    waiting_ = true;
    return false;
  }
  // Lock-step: the clock waits for the capture (extraction and commit on the teach worker),
  // so the next leg starts at the same simulated time on every run and machine; polling
  // status() let the wait, and with it the odometry's noise, depend on the machine's load.
  // On the wall clock the engine must not block: poll.
  const auto wait =
      eng_.clock().isSimulated() ? std::chrono::milliseconds(60'000) : std::chrono::milliseconds(0);
  if (const auto outcome = teach_->awaitCapture(captureId_, wait)) {
    if (!outcome->ok) error = "capture '" + leg.capture->name + "' failed: " + outcome->error;
    captured.push_back(*outcome);
    return nextLeg();
  }
  return false;
}

bool ScriptedDrive::nextLeg() {
  *heading_ += commandedHeading(legs_[leg_].drive, 1e9);
  ++leg_;
  legStart_.reset();
  waiting_ = false;
  return leg_ >= legs_.size();
}

}  // namespace visnav::app
