#pragma once
// The recent odometry and pan-tilt samples with their acquisition times, so that consumers of a
// camera frame get the robot state at the frame's own timestamp rather than at the cycle's
// (issue 9 item 3: the flow's rotation purge and the controllers need matching times under
// 50-150 ms camera latency). Linear interpolation between the two samples around the time
// (heading along the shorter arc); a time before the oldest kept sample, or more than
// `maxHold` after the newest, has no answer.

#include <deque>
#include <optional>

#include "visnav/hardware/devices.h"

namespace visnav::hardware {

/// `a` at s = 0, `b` at s = 1 (pose, twist; the stamp interpolated too).
Odometry interpolate(const Odometry& a, const Odometry& b, double s);
PanTiltState interpolate(const PanTiltState& a, const PanTiltState& b, double s);

class SensorHistory {
 public:
  /// Samples older than `span` behind the newest are dropped.
  explicit SensorHistory(Duration span = std::chrono::seconds(2));

  /// Add a sample (by its own stamp); one not newer than the last is ignored.
  void add(const Odometry& odometry);
  void add(const PanTiltState& panTilt);
  void clear();

  std::optional<Odometry> odometryAt(Time t,
                                     Duration maxHold = std::chrono::milliseconds(100)) const;
  std::optional<PanTiltState> panTiltAt(Time t,
                                        Duration maxHold = std::chrono::milliseconds(100)) const;

  std::size_t odometrySamples() const { return odometry_.size(); }

 private:
  Duration span_;
  std::deque<Odometry> odometry_;
  std::deque<PanTiltState> panTilt_;
};

}  // namespace visnav::hardware
