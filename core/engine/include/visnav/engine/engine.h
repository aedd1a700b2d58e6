#pragma once
// The engine: one thread that owns the hardware and runs a fixed-rate cycle paced by a Clock
// (docs/architecture.md, "One control cycle"):
//   commands -> read devices -> scheduled tasks -> safety stage -> actuators -> telemetry.
// Every device call is guarded by a deadline; a fault latches a safe stop (all actuators
// commanded to zero) until the operator resumes.

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "visnav/engine/command_queue.h"
#include "visnav/engine/device_set.h"
#include "visnav/engine/rate_schedule.h"
#include "visnav/engine/telemetry.h"
#include "visnav/hardware/sensor_history.h"

namespace visnav::engine {

using namespace std::chrono_literals;

struct EngineConfig {
  hardware::Duration period = 33'333'333ns;     ///< 30 Hz
  hardware::Duration deadManTimeout = 250ms;    ///< teleop lapses after this without a command
  hardware::Duration deviceDeadline = 250ms;    ///< per device call
  hardware::Duration cameraPeriod = 0ns;        ///< 0 = grab every cycle
  std::optional<hardware::Duration> stopAfter;  ///< end the loop at this clock time
  /// On the wall clock, run the engine thread with SCHED_FIFO when the OS allows it.
  bool realtimePriority = true;

  // Watchdog and safety stage (docs/safety.md). A tripped check latches a safe stop.
  /// Deadline of a camera's grab; 0 = deviceDeadline. A frozen camera stops the robot after it.
  hardware::Duration cameraDeadline = 0ns;
  /// A camera whose frames stop advancing (same stamp and sequence) for this long is silent;
  /// 0 = not checked. Must exceed cameraPeriod.
  hardware::Duration cameraSilence = 500ms;
  /// Odometry whose stamp stops advancing for this long is silent; 0 = not checked.
  hardware::Duration odometrySilence = 500ms;
  /// Odometry that moves further than this between two reads has jumped; 0 = not checked.
  double odometryJumpMetres = 0.5;
  double odometryJumpRadians = 1.0;
  /// On the wall clock, a cycle whose work before actuation exceeds overrunFactor x period is
  /// stopped before it actuates; 0 = not checked. (Lock-step runs wait for the work.) A cycle
  /// still stuck past that limit (a task that blocks) is stopped by the cycle supervisor from
  /// its own thread: the actuators get their zero command while the engine thread is stuck.
  double overrunFactor = 10.0;
  /// Acceleration limits of the safety stage (m/s^2, rad/s^2, pan-tilt rad/s^2); 0 = off (the
  /// base then applies only its own wheel limits). Stopping is never limited.
  double maxLinearAccel = 0.0, maxAngularAccel = 0.0, maxPanTiltAccel = 0.0;
  /// A command beyond this multiple of a device limit is a controller fault, not a value to
  /// saturate: the safety stage safe-stops (docs/safety.md section 1); 0 = saturate always.
  double outOfRangeFactor = 10.0;
};

/// What a scheduled task sees of the cycle: sensor data only, never ground truth.
struct CycleContext {
  hardware::Time now{0};
  std::uint64_t cycle = 0;
  const hardware::Odometry& odometry;
  const hardware::PanTiltState& panTilt;
  const std::vector<NamedFrame>& frames;
  /// Outputs of the tasks so far (this and earlier cycles); a task put()s its own here and it
  /// reaches telemetry at the end of the cycle.
  TaskProducts& products;
  /// The last two seconds of odometry and pan-tilt samples: the state at a frame's own stamp
  /// (history->odometryAt(frame.stamp)); null outside the engine (tests may leave it out).
  const hardware::SensorHistory* history = nullptr;
};

struct EngineReport {
  std::uint64_t cycles = 0;
  double meanCycleMs = 0, medianCycleMs = 0, p99CycleMs = 0, maxCycleMs = 0;  ///< work per cycle
  double meanPeriodMs = 0, p99PeriodErrorMs = 0;  ///< |period - nominal|, wall clock
  std::uint64_t framesRendered = 0;
  std::string stopReason;           ///< empty when no stop was latched
  bool realtimeScheduling = false;  ///< the wall-clock loop ran with SCHED_FIFO
  std::vector<TaskTiming> tasks;    ///< each scheduled task's run times (addTask's names)
};

class Engine {
 public:
  Engine(EngineConfig config, std::shared_ptr<hardware::Clock> clock, DeviceSet devices);
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  /// Add work to the multi-rate schedule (before start()). Runs on the engine thread after the
  /// devices are read; the commands it post()s are applied in the same cycle's actuation.
  /// A TaskKind::LockStepWait task's time is counted in Telemetry::waitMs, not taskMs.
  void addTask(std::string name, hardware::Duration period,
               std::function<void(const CycleContext&)> task, TaskKind kind = TaskKind::Work);

  void start();
  /// Ask the loop to end after the current cycle, and wait for it.
  void stop();
  /// Wait until the loop has ended by itself (stopAfter, Shutdown command).
  void waitUntilStopped();
  bool running() const { return running_.load(); }

  /// Thread-safe; read at the start of the next cycle.
  void post(Command c) { commands_.push(std::move(c)); }
  /// Thread-safe, async-signal-safe: latch the emergency stop; honoured in the current cycle.
  void emergencyStop() { estopRequest_.store(true); }

  std::shared_ptr<const Telemetry> telemetry() const { return channel_.latest(); }
  EngineReport report() const;
  const hardware::Clock& clock() const { return *clock_; }
  const EngineConfig& config() const { return config_; }

 private:
  struct Guards;
  void loop();
  void cycle(hardware::Time now);
  void handleCommands(hardware::Time now);
  void readDevices(hardware::Time now);
  void grabCameras(hardware::Time now);
  void actuate(hardware::Time now);
  void publish(hardware::Time now, double cycleMs);
  void latchFault(const std::string& message);
  /// Silence checks of the sensor watchdog; after a Resume, grab fresh frames first.
  void checkSensors(hardware::Time now);
  void zeroActuators(hardware::Time now);
  /// Wall clock: watch the cycle's work from a second thread (see overrunFactor).
  void supervise();

  EngineConfig config_;
  std::shared_ptr<hardware::Clock> clock_;
  DeviceSet devices_;
  std::unique_ptr<Guards> guards_;
  CommandQueue commands_;
  TelemetryChannel channel_;
  std::atomic<bool> estopRequest_{false}, stopRequest_{false}, running_{false};
  bool realtimeScheduling_ = false;
  std::thread thread_;
  /// Steady-clock ns at which the current cycle's work before actuation began; 0 = none.
  std::atomic<std::int64_t> workStartNs_{0};
  std::atomic<bool> supervisorQuit_{false};

  struct State;
  std::unique_ptr<State> state_;  // engine-thread state
  mutable std::mutex reportMutex_;
  EngineReport report_;
};

}  // namespace visnav::engine
