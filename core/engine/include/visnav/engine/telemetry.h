#pragma once
// The immutable snapshot the engine publishes once per cycle. Readers (UI, CLI, tests) take the
// latest one and drop the rest; nothing in it is ever modified after publication.

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "visnav/engine/task_products.h"
#include "visnav/hardware/devices.h"
#include "visnav/sim/simulator_oracle.h"

namespace visnav::engine {

enum class DeviceState { Ok, Fault };

struct DeviceStatus {
  std::string name;
  DeviceState state = DeviceState::Ok;
  std::string message;    ///< why it faulted
  double lastCallMs = 0;  ///< duration of the device's last call
  std::uint64_t calls = 0;
};

struct NamedFrame {
  std::string camera;  ///< "pantilt", "omni", ...
  hardware::Frame frame;
};

struct Telemetry {
  std::uint64_t cycle = 0;
  hardware::Time time{0};
  hardware::Odometry odometry;
  hardware::PanTiltState panTilt;
  geometry::Twist2D commandedTwist;  ///< what went to the base this cycle, after the safety stage
  double commandedPanRate = 0, commandedTiltRate = 0;
  bool emergencyStop = false;  ///< latched e-stop (operator)
  bool safeStop = false;       ///< latched stop after a fault
  std::string stopReason;
  bool teleopActive = false;  ///< a teleop command is within its dead-man timeout
  /// An AutonomousMotion command is within its dead-man and drives (teleop is not overriding).
  bool autonomyActive = false;
  std::string autonomySource;  ///< its source while autonomyActive
  std::vector<DeviceStatus> devices;
  std::vector<NamedFrame> frames;  ///< newest frame of each camera
  std::uint64_t framesRendered = 0;
  double cycleMs = 0;  ///< work time of the last cycle
  /// Of cycleMs, the scheduled tasks' (perception, localization, behaviours, mission): without
  /// the device reads and camera grabs, which in the lock-step simulator include its rendering,
  /// and without the lock-step waits.
  double taskMs = 0;
  /// Of cycleMs, the lock-step waits for background jobs (TaskKind::LockStepWait: localization
  /// collecting its SIFT job, so the simulated clock does not run ahead of it).
  double waitMs = 0;
  double meanCycleMs = 0;  ///< since start
  double rateHz = 0;       ///< achieved cycle rate over the last second of clock time
  /// Latest output of each scheduled task (perception, teach, localization, ...).
  TaskProducts products;
  /// Simulator ground truth, for the sim-only status readout and tests. Controllers never read
  /// telemetry; they get only sensor data.
  std::optional<sim::GroundTruth> groundTruth;
};

/// Latest-value channel: publish swaps a shared_ptr under a mutex; latest never blocks long.
class TelemetryChannel {
 public:
  void publish(std::shared_ptr<const Telemetry> t) {
    std::lock_guard lock(mutex_);
    latest_ = std::move(t);
  }
  std::shared_ptr<const Telemetry> latest() const {
    std::lock_guard lock(mutex_);
    return latest_;
  }

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<const Telemetry> latest_ = std::make_shared<Telemetry>();
};

}  // namespace visnav::engine
