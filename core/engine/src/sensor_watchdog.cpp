#include "visnav/engine/sensor_watchdog.h"

#include <cmath>

namespace visnav::engine {

using Ms = std::chrono::duration<double, std::milli>;

namespace {

std::string ms(hardware::Duration d) {
  return std::to_string(std::lround(Ms(d).count())) + " ms";
}

}  // namespace

SensorWatchdog::SensorWatchdog(SensorWatchdogLimits limits, std::size_t cameras)
    : limits_(limits), cameras_(cameras) {}

void SensorWatchdog::start(hardware::Time now) {
  if (!odometry_.lastNew) odometry_.lastNew = now;
  for (auto& c : cameras_)
    if (!c.lastNew) c.lastNew = now;
}

std::optional<std::string> SensorWatchdog::odometry(const hardware::Odometry& odo,
                                                    hardware::Time now) {
  if (odo.stamp != odometry_.stamp) {
    odometry_.stamp = odo.stamp;
    odometry_.lastNew = now;
  }
  std::optional<std::string> fault;
  if (lastPose_) {
    const double d = geometry::distance(*lastPose_, odo.pose);
    const double turn = std::abs(geometry::wrapAngle(odo.pose.theta - lastPose_->theta));
    if (limits_.odometryJumpMetres > 0 && d > limits_.odometryJumpMetres)
      fault = "odometry jumped " + std::to_string(d) + " m between two reads (limit " +
              std::to_string(limits_.odometryJumpMetres) + " m)";
    else if (limits_.odometryJumpRadians > 0 && turn > limits_.odometryJumpRadians)
      fault = "odometry heading jumped " + std::to_string(turn) + " rad between two reads (limit " +
              std::to_string(limits_.odometryJumpRadians) + " rad)";
  }
  lastPose_ = odo.pose;
  return fault;
}

void SensorWatchdog::frame(std::size_t camera, const hardware::Frame& frame, hardware::Time now) {
  auto& c = cameras_.at(camera);
  if (frame.stamp != c.stamp || frame.sequence != c.sequence) {
    c.stamp = frame.stamp;
    c.sequence = frame.sequence;
    c.lastNew = now;
  }
}

std::optional<std::string> SensorWatchdog::odometrySilent(hardware::Time now) const {
  if (limits_.odometrySilence <= hardware::Duration{0} || !odometry_.lastNew ||
      now - *odometry_.lastNew <= limits_.odometrySilence)
    return std::nullopt;
  return "readOdometry delivered no new reading for " + ms(now - *odometry_.lastNew) + " (limit " +
         ms(limits_.odometrySilence) + ")";
}

std::optional<std::string> SensorWatchdog::cameraSilent(std::size_t camera,
                                                        hardware::Time now) const {
  const auto& c = cameras_.at(camera);
  if (limits_.cameraSilence <= hardware::Duration{0} || !c.lastNew ||
      now - *c.lastNew <= limits_.cameraSilence)
    return std::nullopt;
  return "grab delivered no new frame for " + ms(now - *c.lastNew) + " (limit " +
         ms(limits_.cameraSilence) + ")";
}

void SensorWatchdog::resume() {
  lastPose_.reset();
}

}  // namespace visnav::engine
