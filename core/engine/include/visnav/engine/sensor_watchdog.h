#pragma once
// Checks of the sensor stream the engine reads every cycle (docs/safety.md): a device whose data
// stops advancing is silent, and odometry that moves further between two reads than the robot
// can is a jump. Either is a device fault: the engine latches a safe stop naming the device.
// Pure bookkeeping on clock time; the engine owns one and feeds it what the devices returned.

#include <optional>
#include <string>
#include <vector>

#include "visnav/hardware/clock.h"
#include "visnav/hardware/devices.h"
#include "visnav/hardware/frame.h"

namespace visnav::engine {

struct SensorWatchdogLimits {
  hardware::Duration odometrySilence{0};  ///< 0 = not checked
  double odometryJumpMetres = 0.0;        ///< 0 = not checked
  double odometryJumpRadians = 0.0;       ///< 0 = not checked
  hardware::Duration cameraSilence{0};    ///< 0 = not checked
};

class SensorWatchdog {
 public:
  SensorWatchdog(SensorWatchdogLimits limits, std::size_t cameras);

  /// Odometry read at `now`; returns a fault message when it jumped from the previous read.
  std::optional<std::string> odometry(const hardware::Odometry& odo, hardware::Time now);
  /// Camera i delivered `frame` at `now` (a frame with the stamp and sequence of the previous
  /// one is not new).
  void frame(std::size_t camera, const hardware::Frame& frame, hardware::Time now);
  /// Silence checks at `now`: why the odometry / camera i is silent, or nullopt.
  std::optional<std::string> odometrySilent(hardware::Time now) const;
  std::optional<std::string> cameraSilent(std::size_t camera, hardware::Time now) const;
  /// The operator resumed: the next odometry read is the new jump baseline. Silence timers are
  /// kept, so a device that is still silent faults again at once.
  void resume();
  void start(hardware::Time now);

 private:
  struct Stream {
    std::optional<hardware::Time> lastNew;  ///< clock time the data last advanced
    hardware::Time stamp{-1};
    std::uint64_t sequence = 0;
  };
  SensorWatchdogLimits limits_;
  Stream odometry_;
  std::optional<geometry::RobotPose> lastPose_;
  std::vector<Stream> cameras_;
};

}  // namespace visnav::engine
