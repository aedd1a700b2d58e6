#include "visnav/engine/engine.h"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <cmath>
#include <deque>

#include "visnav/engine/cycle_statistics.h"
#include "visnav/engine/device_guard.h"
#include "visnav/engine/rate_schedule.h"
#include "visnav/engine/safety_stage.h"
#include "visnav/engine/sensor_watchdog.h"
#include "visnav/sim/simulation.h"

namespace visnav::engine {

using hardware::Duration;
using hardware::Time;
using Ms = std::chrono::duration<double, std::milli>;

struct Engine::Guards {
  std::unique_ptr<DeviceGuard> base, panTilt;
  std::vector<std::unique_ptr<DeviceGuard>> cameras;

  bool anyStuck() const {
    if (base && base->stuck()) return true;
    if (panTilt && panTilt->stuck()) return true;
    for (const auto& c : cameras)
      if (c->stuck()) return true;
    return false;
  }
  /// Resume: clear every fault whose device is no longer blocked.
  void clearFaults() {
    if (base) base->clearFault();
    if (panTilt) panTilt->clearFault();
    for (const auto& c : cameras) c->clearFault();
  }
  std::string firstFault() const {
    if (base && base->faulted()) return base->faultMessage();
    if (panTilt && panTilt->faulted()) return panTilt->faultMessage();
    for (const auto& c : cameras)
      if (c->faulted()) return c->faultMessage();
    return {};
  }
};

struct Engine::State {
  std::uint64_t cycle = 0;
  hardware::Odometry odometry;
  hardware::PanTiltState panTilt;
  std::vector<NamedFrame> frames;
  std::uint64_t framesRendered = 0;
  geometry::Twist2D teleop;
  std::optional<Time> teleopTime;
  PanTiltRates panTiltRates;
  std::optional<Time> panTiltTime;
  AutonomousMotion autonomous;
  std::optional<Time> autonomousTime;
  geometry::Twist2D commanded;
  double commandedPan = 0, commandedTilt = 0;
  bool estop = false, safeStop = false;
  std::string stopReason;
  bool shutdown = false;
  RateSchedule sensors, tasks;
  TaskProducts products;
  hardware::SensorHistory history;
  CycleStatistics cycleMs, periodErrorMs, periodMs;
  double lastTaskMs = 0;  ///< the scheduled tasks' share of the last cycle's work
  double lastWaitMs = 0;  ///< of the last cycle, the lock-step waits (TaskKind::LockStepWait)
  std::optional<Time> lastStart;
  std::deque<Time> recentStarts;
  std::optional<SensorWatchdog> watchdog;
  std::optional<Time> lastActuation;
  bool grabNow = false;  ///< a Resume asks for fresh frames before the cycle actuates
  /// A Resume asks for fresh device readings before the silence checks (a faulted base was not
  /// read, so its last reading is as old as the fault).
  bool readNow = false;
  /// Read once at construction: a plugin that later throws or blocks in every call must not
  /// take the engine thread with it (limits() is not a guarded call).
  hardware::BaseLimits baseLimits;
  hardware::PanTiltLimits panTiltLimits;
};

Engine::Engine(EngineConfig config, std::shared_ptr<hardware::Clock> clock, DeviceSet devices)
    : config_(config),
      clock_(std::move(clock)),
      devices_(std::move(devices)),
      guards_(std::make_unique<Guards>()),
      state_(std::make_unique<State>()) {
  if (devices_.base)
    guards_->base = std::make_unique<DeviceGuard>(devices_.base->name(), config_.deviceDeadline);
  if (devices_.panTilt)
    guards_->panTilt =
        std::make_unique<DeviceGuard>(devices_.panTilt->name(), config_.deviceDeadline);
  const Duration cameraDeadline =
      config_.cameraDeadline > Duration{0} ? config_.cameraDeadline : config_.deviceDeadline;
  for (const auto& cam : devices_.cameras) {
    guards_->cameras.push_back(std::make_unique<DeviceGuard>(cam->name(), cameraDeadline));
    state_->frames.push_back({cam->name(), {}});
  }
  state_->watchdog.emplace(SensorWatchdogLimits{config_.odometrySilence, config_.odometryJumpMetres,
                                                config_.odometryJumpRadians, config_.cameraSilence},
                           devices_.cameras.size());
  state_->sensors.add("cameras", config_.cameraPeriod, [this](Time now) { grabCameras(now); });
  if (devices_.base) state_->baseLimits = devices_.base->limits();
  if (devices_.panTilt) state_->panTiltLimits = devices_.panTilt->limits();
}

Engine::~Engine() {
  stop();
  if (guards_->anyStuck()) {
    // A device call is still blocked inside the plugin; its thread is detached. Keep the
    // plugin loaded for the rest of the process so that call can return into mapped code.
    new DeviceSet(devices_);  // intentional leak
  }
}

void Engine::addTask(std::string name, Duration period,
                     std::function<void(const CycleContext&)> task, TaskKind kind) {
  state_->tasks.add(
      std::move(name), period,
      [this, task = std::move(task)](Time now) {
        const CycleContext ctx{now,
                               state_->cycle,
                               state_->odometry,
                               state_->panTilt,
                               state_->frames,
                               state_->products,
                               &state_->history};
        task(ctx);
      },
      Duration(0), kind);
}

void Engine::start() {
  if (running_.exchange(true)) return;
  stopRequest_ = false;
  thread_ = std::thread([this] { loop(); });
}

void Engine::stop() {
  stopRequest_ = true;
  if (thread_.joinable()) thread_.join();
}

void Engine::waitUntilStopped() {
  if (thread_.joinable()) thread_.join();
}

void Engine::loop() {
  if (!clock_->isSimulated() && config_.realtimePriority) {
    // Real hardware: ask for a real-time scheduling class so the period holds while other
    // programs load the CPU. Without the privilege the engine runs at normal priority.
    sched_param param{};
    param.sched_priority = 20;
    realtimeScheduling_ = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param) == 0;
    if (realtimeScheduling_) {
      // The device workers carry the commands to the hardware: same class, or a stop waits
      // behind other programs for its worker to be scheduled.
      if (guards_->base) guards_->base->setRealtimePriority(param.sched_priority);
      if (guards_->panTilt) guards_->panTilt->setRealtimePriority(param.sched_priority);
      for (const auto& c : guards_->cameras) c->setRealtimePriority(param.sched_priority);
    }
  }
  // Created here, so it inherits the engine thread's scheduling class.
  std::thread supervisor;
  if (!clock_->isSimulated() && config_.overrunFactor > 0) {
    supervisorQuit_ = false;
    supervisor = std::thread([this] { supervise(); });
  }
  const Time t0 = clock_->now();
  Time planned = t0;
  while (!stopRequest_.load() && !state_->shutdown) {
    // A cycle due within 1 ms of stopAfter is not run: 30 Hz is not a whole number of ns.
    if (config_.stopAfter && planned + 1ms > *config_.stopAfter) break;
    // Lock-step runs on the planned grid exactly; the wall clock uses the actual start time.
    const Time now = clock_->isSimulated() ? planned : clock_->now();
    const auto work0 = std::chrono::steady_clock::now();
    cycle(now);
    const double workMs = Ms(std::chrono::steady_clock::now() - work0).count();
    state_->cycleMs.add(workMs);
    publish(now, workMs);
    planned += config_.period;
    const Time late = clock_->now();
    if (late > planned) planned += config_.period * ((late - planned) / config_.period);  // overrun
    clock_->sleepUntil(planned);
  }
  supervisorQuit_ = true;
  if (supervisor.joinable()) supervisor.join();
  zeroActuators(clock_->isSimulated() ? planned : clock_->now());
  state_->lastTaskMs = state_->lastWaitMs = 0.0;  // the stopped engine's last telemetry: no work
  publish(clock_->isSimulated() ? planned : clock_->now(), 0.0);
  {
    std::lock_guard lock(reportMutex_);
    report_.cycles = state_->cycle;
    report_.meanCycleMs = state_->cycleMs.mean();
    report_.medianCycleMs = state_->cycleMs.percentile(50);
    report_.p99CycleMs = state_->cycleMs.percentile(99);
    report_.maxCycleMs = state_->cycleMs.max();
    report_.meanPeriodMs = state_->periodMs.mean();
    report_.p99PeriodErrorMs = state_->periodErrorMs.percentile(99);
    report_.framesRendered = state_->framesRendered;
    report_.stopReason = state_->stopReason;
    report_.realtimeScheduling = realtimeScheduling_;
    report_.tasks = state_->tasks.timings();
  }
  running_ = false;
}

void Engine::cycle(Time now) {
  auto& s = *state_;
  if (s.lastStart) {
    const double period = Ms(now - *s.lastStart).count();
    s.periodMs.add(period);
    s.periodErrorMs.add(std::abs(period - Ms(config_.period).count()));
  }
  if (!s.lastStart) s.watchdog->start(now);
  s.lastStart = now;
  s.recentStarts.push_back(now);
  const auto work0 = std::chrono::steady_clock::now();
  workStartNs_ =
      std::chrono::duration_cast<std::chrono::nanoseconds>(work0.time_since_epoch()).count();
  while (!s.recentStarts.empty() && now - s.recentStarts.front() > std::chrono::seconds(1))
    s.recentStarts.pop_front();

  handleCommands(now);
  readDevices(now);
  s.sensors.runDue(now);
  checkSensors(now);
  const auto tasks0 = std::chrono::steady_clock::now();
  const auto due = s.tasks.runDue(now);
  // The tasks' share of the cycle, without the bookkeeping between them; lock-step waits apart.
  s.lastTaskMs = std::max(0.0, Ms(std::chrono::steady_clock::now() - tasks0).count() - due.waitMs);
  s.lastWaitMs = due.waitMs;
  handleCommands(now);               // an e-stop raised by a task or another thread in this cycle
  if (s.grabNow) checkSensors(now);  // a Resume from a task: the devices must still be back
  if (!clock_->isSimulated() && config_.overrunFactor > 0) {
    // Watchdog: the work so far overran; this cycle's commands are too late to be trusted.
    const Ms work = std::chrono::steady_clock::now() - work0;
    const Ms limit = Ms(config_.period) * config_.overrunFactor;
    if (work > limit)
      latchFault("cycle overrun: " + std::to_string(std::lround(work.count())) +
                 " ms of work before actuation, limit " +
                 std::to_string(std::lround(limit.count())) + " ms (" +
                 std::to_string(config_.overrunFactor) + " x the period)");
  }
  workStartNs_ = 0;  // the supervisor's zero, if it sent one, is followed by this cycle's
  actuate(now);      // (which the overrun check above has made zero as well)
  ++s.cycle;
}

void Engine::supervise() {
  // Only device guards are touched here (thread-safe); the engine-thread state is not.
  using namespace std::chrono;
  const auto limit = duration_cast<nanoseconds>(config_.period * config_.overrunFactor);
  const auto poll = std::max(duration_cast<nanoseconds>(config_.period / 8), nanoseconds(1ms));
  std::int64_t zeroedFor = 0;  // the stuck cycle already given its zero command
  while (!supervisorQuit_.load()) {
    std::this_thread::sleep_for(poll);
    const std::int64_t start = workStartNs_.load();
    if (start == 0 || start == zeroedFor) continue;
    const auto now = duration_cast<nanoseconds>(steady_clock::now().time_since_epoch()).count();
    if (now - start <= limit.count()) continue;
    zeroedFor = start;
    const Time t = clock_->now();
    if (auto base = devices_.base)
      guards_->base->runDespiteFault("setTwist", [base, t] { base->setTwist({}, t); });
    if (auto pt = devices_.panTilt)
      guards_->panTilt->runDespiteFault("setRates", [pt, t] { pt->setRates(0.0, 0.0, t); });
  }
}

void Engine::handleCommands(Time now) {
  auto& s = *state_;
  if (estopRequest_.exchange(false) && !s.estop) {
    s.estop = true;
    if (s.stopReason.empty()) s.stopReason = "emergency stop";
  }
  for (auto& c : commands_.drain()) {
    if (auto* t = std::get_if<TeleopTwist>(&c)) {
      if (s.estop || s.safeStop) continue;  // resuming needs fresh input
      s.teleop = t->twist;
      s.teleopTime = now;
    } else if (auto* p = std::get_if<PanTiltRates>(&c)) {
      if (s.estop || s.safeStop) continue;
      s.panTiltRates = *p;
      s.panTiltTime = now;
    } else if (auto* m = std::get_if<AutonomousMotion>(&c)) {
      if (s.estop || s.safeStop) continue;
      s.autonomous = std::move(*m);
      s.autonomousTime = now;
    } else if (std::holds_alternative<Resume>(c)) {
      guards_->clearFaults();  // a device still blocked in a call stays faulted
      s.watchdog->resume();
      s.grabNow = true;
      s.readNow = true;
      const std::string fault = guards_->firstFault();
      s.estop = false;
      s.teleopTime.reset();
      s.panTiltTime.reset();
      s.autonomousTime.reset();
      if (fault.empty()) {
        s.safeStop = false;
        s.stopReason.clear();
      } else {
        s.safeStop = true;
        s.stopReason = "cannot resume: " + fault;
      }
    } else if (auto* f = std::get_if<SafeStop>(&c)) {
      latchFault(f->reason);
      s.teleopTime.reset();  // resuming needs fresh input
      s.panTiltTime.reset();
      s.autonomousTime.reset();
    } else if (std::holds_alternative<Shutdown>(c)) {
      s.shutdown = true;
    }
  }
}

void Engine::latchFault(const std::string& message) {
  auto& s = *state_;
  if (!s.safeStop) s.stopReason = "safe stop: " + message;
  s.safeStop = true;
}

void Engine::readDevices(Time now) {
  auto& s = *state_;
  s.readNow = false;
  if (auto base = devices_.base; base && !guards_->base->faulted()) {
    auto odo = guards_->base->call<hardware::Odometry>(
        "readOdometry", [base, now] { return base->readOdometry(now); });
    if (odo && !(std::isfinite(odo->pose.x) && std::isfinite(odo->pose.z) &&
                 std::isfinite(odo->pose.theta) && std::isfinite(odo->twist.v) &&
                 std::isfinite(odo->twist.omega))) {
      guards_->base->fault("readOdometry returned a non-finite pose or twist");
      odo.reset();
    }
    if (odo)
      if (auto jump = s.watchdog->odometry(*odo, now)) {
        guards_->base->fault(*jump);
        odo.reset();
      }
    if (odo) {
      s.odometry = *odo;
      s.history.add(*odo);
    }
  }
  if (auto pt = devices_.panTilt; pt && !guards_->panTilt->faulted()) {
    auto st =
        guards_->panTilt->call<hardware::PanTiltState>("read", [pt, now] { return pt->read(now); });
    if (st && !(std::isfinite(st->pan) && std::isfinite(st->tilt))) {
      guards_->panTilt->fault("read returned a non-finite pan or tilt");
      st.reset();
    }
    if (st) {
      s.panTilt = *st;
      s.history.add(*st);
    }
  }
  const std::string fault = guards_->firstFault();
  if (!fault.empty()) latchFault(fault);
}

void Engine::checkSensors(Time now) {
  auto& s = *state_;
  if (s.readNow) readDevices(now);  // no read since a Resume (one handled after the tasks)
  if (s.grabNow) grabCameras(now);  // no grab since a Resume: fresh frames before actuating
  if (devices_.base && !guards_->base->faulted())
    if (auto why = s.watchdog->odometrySilent(now)) guards_->base->fault(*why);
  for (std::size_t i = 0; i < guards_->cameras.size(); ++i)
    if (!guards_->cameras[i]->faulted())
      if (auto why = s.watchdog->cameraSilent(i, now)) guards_->cameras[i]->fault(*why);
  const std::string fault = guards_->firstFault();
  if (!fault.empty()) latchFault(fault);
}

void Engine::grabCameras(Time now) {
  auto& s = *state_;
  s.grabNow = false;
  for (std::size_t i = 0; i < devices_.cameras.size(); ++i) {
    auto& guard = *guards_->cameras[i];
    if (guard.faulted()) continue;
    auto cam = devices_.cameras[i];
    auto frame = guard.call<hardware::Frame>("grab", [cam, now] { return cam->grab(now); });
    if (frame && frame->image.empty()) {
      guard.fault("grab returned an empty image");
      frame.reset();
    }
    if (frame) {
      s.watchdog->frame(i, *frame, now);
      s.frames[i].frame = std::move(*frame);
      ++s.framesRendered;
    }
  }
  const std::string fault = guards_->firstFault();
  if (!fault.empty()) latchFault(fault);
}

void Engine::actuate(Time now) {
  auto& s = *state_;
  const bool stopped = s.estop || s.safeStop;
  const auto live = [&](const std::optional<Time>& t) {
    return !stopped && t && now - *t <= config_.deadManTimeout;
  };
  // The operator's teleop overrides an autonomous controller while it is within its dead-man.
  geometry::Twist2D twist;
  if (live(s.teleopTime))
    twist = s.teleop;
  else if (live(s.autonomousTime))
    twist = s.autonomous.twist;
  PanTiltRates rates;
  if (live(s.panTiltTime))
    rates = s.panTiltRates;
  else if (live(s.autonomousTime) && s.autonomous.drivesPanTilt)
    rates = {s.autonomous.pan, s.autonomous.tilt};
  const double dt = hardware::toSeconds(s.lastActuation ? now - *s.lastActuation : config_.period);
  s.lastActuation = now;

  if (auto base = devices_.base; base && !guards_->base->faulted()) {
    const auto verdict = limitTwist(twist, s.baseLimits, config_.outOfRangeFactor);
    if (verdict.fault) latchFault("base: " + *verdict.fault);
    s.commanded = (s.estop || s.safeStop)
                      ? geometry::Twist2D{}
                      : limitAcceleration(verdict.twist, s.commanded, config_.maxLinearAccel,
                                          config_.maxAngularAccel, dt);
    const auto cmd = s.commanded;
    guards_->base->run("setTwist", [base, cmd, now] { base->setTwist(cmd, now); });
  } else if (base) {
    // A faulted base still gets its zero command (unless a call is blocked inside it): it
    // holds the last twist it was given.
    s.commanded = {};
    guards_->base->runDespiteFault("setTwist", [base, now] { base->setTwist({}, now); });
  } else {
    s.commanded = {};
  }
  if (auto pt = devices_.panTilt; pt && guards_->panTilt->faulted()) {
    s.commandedPan = s.commandedTilt = 0.0;
    guards_->panTilt->runDespiteFault("setRates", [pt, now] { pt->setRates(0.0, 0.0, now); });
  } else if (pt) {
    const auto verdict =
        limitPanTiltRates(rates.pan, rates.tilt, s.panTiltLimits, config_.outOfRangeFactor);
    if (verdict.fault) latchFault("pantilt: " + *verdict.fault);
    const bool zero = s.estop || s.safeStop;
    s.commandedPan =
        zero ? 0.0 : limitRateChange(verdict.pan, s.commandedPan, config_.maxPanTiltAccel, dt);
    s.commandedTilt =
        zero ? 0.0 : limitRateChange(verdict.tilt, s.commandedTilt, config_.maxPanTiltAccel, dt);
    const double p = s.commandedPan, t = s.commandedTilt;
    guards_->panTilt->run("setRates", [pt, p, t, now] { pt->setRates(p, t, now); });
  }
  const std::string fault = guards_->firstFault();
  if (!fault.empty()) latchFault(fault);
}

void Engine::zeroActuators(Time now) {
  auto& s = *state_;
  s.commanded = {};
  s.commandedPan = s.commandedTilt = 0.0;
  if (auto base = devices_.base)
    guards_->base->runDespiteFault("setTwist", [base, now] { base->setTwist({}, now); });
  if (auto pt = devices_.panTilt)
    guards_->panTilt->runDespiteFault("setRates", [pt, now] { pt->setRates(0.0, 0.0, now); });
}

void Engine::publish(Time now, double cycleMs) {
  const auto& s = *state_;
  auto t = std::make_shared<Telemetry>();
  t->cycle = s.cycle;
  t->time = now;
  t->odometry = s.odometry;
  t->panTilt = s.panTilt;
  t->commandedTwist = s.commanded;
  t->commandedPanRate = s.commandedPan;
  t->commandedTiltRate = s.commandedTilt;
  t->emergencyStop = s.estop;
  t->safeStop = s.safeStop;
  t->stopReason = s.stopReason;
  t->teleopActive = s.teleopTime && now - *s.teleopTime <= config_.deadManTimeout;
  t->autonomyActive = !t->teleopActive && !s.estop && !s.safeStop && s.autonomousTime &&
                      now - *s.autonomousTime <= config_.deadManTimeout;
  if (t->autonomyActive) t->autonomySource = s.autonomous.source;
  auto status = [](const DeviceGuard& g) {
    DeviceStatus d;
    d.name = g.device();
    d.state = g.faulted() ? DeviceState::Fault : DeviceState::Ok;
    d.message = g.faultMessage();
    d.lastCallMs = g.lastCallMs();
    d.calls = g.calls();
    return d;
  };
  if (guards_->base) t->devices.push_back(status(*guards_->base));
  if (guards_->panTilt) t->devices.push_back(status(*guards_->panTilt));
  for (const auto& g : guards_->cameras) t->devices.push_back(status(*g));
  t->frames = s.frames;
  t->products = s.products;
  t->framesRendered = s.framesRendered;
  t->cycleMs = cycleMs;
  t->taskMs = s.lastTaskMs;
  t->waitMs = s.lastWaitMs;
  t->meanCycleMs = s.cycleMs.mean();
  t->rateHz = s.recentStarts.size() > 1
                  ? static_cast<double>(s.recentStarts.size() - 1) /
                        hardware::toSeconds(s.recentStarts.back() - s.recentStarts.front())
                  : 0.0;
  if (devices_.simulation) t->groundTruth = devices_.simulation->oracle().groundTruth();
  channel_.publish(std::move(t));
}

EngineReport Engine::report() const {
  std::lock_guard lock(reportMutex_);
  return report_;
}

}  // namespace visnav::engine
