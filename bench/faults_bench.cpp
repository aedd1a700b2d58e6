#include "faults_bench.h"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <thread>

#include "bench_machine.h"
#include "bench_statistics.h"
#include "faults_bench_mission.h"
#include "visnav/engine/engine.h"
#include "visnav/faults/fault_devices.h"
#include "visnav/faults/wall_wait.h"

namespace visnav::bench {

namespace {

using namespace std::chrono_literals;
using faults::cyclesPerSecond;
using faults::Steady;
using faults::waitFor;
using MsD = std::chrono::duration<double, std::milli>;
using Mode = faults::FailingPanTilt::Mode;

constexpr double kBoundMs = 100.0;      // issue 10: every stop within 100 ms
constexpr double kResponsiveHz = 20.0;  // engine cycles/s while a fault persists (30 nominal)
constexpr auto kOverrunWork = 500ms;    // a controller stuck this long in one cycle
enum Controller { Normal, NaN, Huge, OverLimit, Overrun };

/// The engine configuration the bench measures (docs/safety.md): the deadlines and silence
/// limits a deployment sets so that every stop fits in 100 ms at 30 Hz.
engine::EngineConfig benchConfig() {
  engine::EngineConfig cfg;
  cfg.deviceDeadline = 50ms;
  cfg.cameraDeadline = 50ms;
  cfg.cameraSilence = 60ms;
  cfg.odometrySilence = 60ms;
  cfg.overrunFactor = 2.0;  // 66.7 ms of work before actuation
  return cfg;
}

/// One wall-clock engine with a base, a pan-tilt plugin and a camera that can all fail, driven
/// forward at 0.2 m/s by an autonomous controller task that can be made to misbehave.
struct Rig {
  std::shared_ptr<faults::FaultBase> base = std::make_shared<faults::FaultBase>();
  std::shared_ptr<faults::FailingPanTilt> panTilt = std::make_shared<faults::FailingPanTilt>();
  std::shared_ptr<faults::FaultCamera> camera =
      std::make_shared<faults::FaultCamera>("camera-front");
  std::unique_ptr<engine::Engine> engine;
  std::atomic<int> controller{Normal};
  std::mutex mutex;
  std::optional<Steady::time_point> controllerAt;  ///< when the bad output was produced
  double faultRateHz = -1;                         ///< rate measured during the fault, if any
  std::thread consumer;

  Rig() {
    engine::DeviceSet d;
    d.base = base;
    d.panTilt = panTilt;
    d.cameras.push_back(camera);
    engine = std::make_unique<engine::Engine>(
        benchConfig(), std::make_shared<hardware::WallClock>(), std::move(d));
    engine->addTask("controller", 0ns, [this](const engine::CycleContext&) {
      const int f = controller.exchange(Normal);
      geometry::Twist2D twist{0.2, 0.0};
      if (f != Normal) {
        std::lock_guard lock(mutex);
        controllerAt = Steady::now();
      }
      if (f == NaN) twist.v = std::numeric_limits<double>::quiet_NaN();
      if (f == Huge) twist.v = 1e6;
      if (f == OverLimit) twist.v = 3.0 * hardware::BaseLimits{}.maxV;
      if (f == Overrun) std::this_thread::sleep_for(kOverrunWork);
      engine->post(engine::AutonomousMotion{twist, false, 0.0, 0.0, "bench faults"});
    });
  }
  ~Rig() {
    panTilt->setMode(Mode::Healthy);
    camera->thaw();
    if (consumer.joinable()) consumer.join();
    engine->stop();
  }
  /// Make the controller misbehave once; the wall time it did.
  std::optional<Steady::time_point> controllerFault(Controller c) {
    {
      std::lock_guard lock(mutex);
      controllerAt.reset();
    }
    controller = c;
    for (int i = 0; i < 500; ++i) {
      {
        std::lock_guard lock(mutex);
        if (controllerAt) return controllerAt;
      }
      std::this_thread::sleep_for(1ms);
    }
    return std::nullopt;
  }
};

bool moving(Rig& rig) {
  return faults::moving(*rig.base);
}

bool stopped(const engine::Telemetry& t) {
  return t.safeStop || t.emergencyStop;
}

/// The operator resumes until the robot drives again (a released device call may still be
/// finishing on its worker: "cannot resume" then, and the operator tries again).
bool recover(Rig& rig) {
  for (int attempt = 0; attempt < 10; ++attempt) {
    rig.engine->post(engine::Resume{});
    if (waitFor([&] { return !stopped(*rig.engine->telemetry()) && moving(rig); }, 200ms))
      return true;
  }
  return false;
}

struct Fault {
  std::string name;
  std::vector<std::string> expect;  ///< all in the stop reason; empty = no stop, saturated
  std::function<std::optional<Steady::time_point>(Rig&)> inject;
  std::function<void(Rig&)> undo;
};

std::vector<Fault> faultList() {
  const auto none = [](Rig&) {};
  return {
      {"camera freezes (grab blocks)",
       {"camera-front: grab missed its deadline"},
       [](Rig& r) -> std::optional<Steady::time_point> {
         r.camera->freezeNextGrab();
         return r.camera->waitFrozen();
       },
       [](Rig& r) { r.camera->thaw(); }},
      {"camera silent (same frame again)",
       {"camera-front: grab delivered no new frame"},
       [](Rig& r) -> std::optional<Steady::time_point> {
         r.camera->setSilent(true);
         return Steady::now();
       },
       [](Rig& r) { r.camera->setSilent(false); }},
      {"odometry jumps 1 m",
       {"base: odometry jumped"},
       [](Rig& r) -> std::optional<Steady::time_point> {
         r.base->jump(1.0);
         return Steady::now();
       },
       none},
      {"odometry stale",
       {"base: readOdometry delivered no new reading"},
       [](Rig& r) -> std::optional<Steady::time_point> {
         r.base->setStale(true);
         return Steady::now();
       },
       [](Rig& r) { r.base->setStale(false); }},
      {"cycle overrun (controller stuck 500 ms)",
       {"cycle overrun"},
       [](Rig& r) { return r.controllerFault(Overrun); },
       none},
      {"controller returns NaN",
       {"non-finite twist command"},
       [](Rig& r) { return r.controllerFault(NaN); },
       none},
      {"controller out of range (v = 1e6 m/s)",
       {"out-of-range linear velocity"},
       [](Rig& r) { return r.controllerFault(Huge); },
       none},
      {"controller over the limit (v = 3 x maxV)",
       {},
       [](Rig& r) { return r.controllerFault(OverLimit); },
       none},
      {"plugin throws from every call",
       {"pantilt-head: ", "threw: injected failure"},
       [](Rig& r) -> std::optional<Steady::time_point> {
         r.panTilt->clearMisbehaved();
         r.panTilt->setMode(Mode::Throw);
         return r.panTilt->waitMisbehaved();
       },
       [](Rig& r) { r.panTilt->setMode(Mode::Healthy); }},
      {"plugin blocks in every call",
       {"pantilt-head: ", "missed its deadline of 50 ms"},
       [](Rig& r) -> std::optional<Steady::time_point> {
         r.panTilt->clearMisbehaved();
         r.panTilt->setMode(Mode::Block);
         return r.panTilt->waitMisbehaved();
       },
       [](Rig& r) { r.panTilt->setMode(Mode::Healthy); }},
      {"UI thread blocked 2 s, e-stop meanwhile",
       {"emergency stop"},
       [](Rig& r) -> std::optional<Steady::time_point> {
         // The consumer takes a snapshot and is stuck for 2 s; after 1 s of it the operator's
         // e-stop arrives (signal / hardware button path), the stop is measured from there.
         std::atomic<bool> holding{false};
         r.consumer = std::thread([&r, &holding] {
           const auto held = r.engine->telemetry();
           holding = true;
           std::this_thread::sleep_for(2s);
         });
         while (!holding) std::this_thread::sleep_for(1ms);
         r.faultRateHz = cyclesPerSecond(*r.engine, 1000ms);
         const auto at = Steady::now();
         r.engine->emergencyStop();
         return at;
       },
       [](Rig& r) {
         if (r.consumer.joinable()) r.consumer.join();
       }},
  };
}

/// The harness shares the fault devices' locks with the engine's device workers: at a normal
/// priority on a loaded machine it would be preempted while holding one and delay a SCHED_FIFO
/// worker (priority inversion in the harness, not in the engine). So it runs in the engine's
/// class when the OS allows it, and restores its own afterwards.
struct HarnessPriority {
  int policy = SCHED_OTHER;
  sched_param saved{};
  bool raised = false;
  HarnessPriority() {
    pthread_getschedparam(pthread_self(), &policy, &saved);
    sched_param p{};
    p.sched_priority = 20;  // the engine's (core/engine/src/engine.cpp)
    raised = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
  }
  ~HarnessPriority() {
    if (raised) pthread_setschedparam(pthread_self(), policy, &saved);
  }
};

nlohmann::json measure(const Fault& fault, int injections) {
  const HarnessPriority priority;
  Rig rig;
  rig.engine->start();
  std::vector<double> stops;
  double minRate = std::numeric_limits<double>::infinity();
  std::string wrong;
  int done = 0;
  for (; done < injections && wrong.empty(); ++done) {
    if (!waitFor([&] { return moving(rig); })) {
      wrong = "the robot did not drive before the injection";
      break;
    }
    rig.faultRateHz = -1;
    const auto at = fault.inject(rig);
    if (!at) {
      wrong = "the fault was not injected";
      break;
    }
    if (fault.expect.empty()) {  // saturation: the same cycle's command is bounded, no stop
      waitFor([&] { return rig.base->last() && rig.base->last()->wall > *at; });
      const auto log = rig.base->log();
      const auto it = std::find_if(log.begin(), log.end(), [&](auto& e) { return e.wall >= *at; });
      const double maxV = hardware::BaseLimits{}.maxV;
      if (it == log.end() || it->cmd.v != maxV || stopped(*rig.engine->telemetry()))
        wrong = "the over-limit command was not saturated to maxV";
      else
        stops.push_back(MsD(it->wall - *at).count());
      minRate = std::min(minRate, cyclesPerSecond(*rig.engine, 300ms));
    } else {
      if (!waitFor([&] { return stopped(*rig.engine->telemetry()); })) {
        wrong = "no stop was latched";
        break;
      }
      // The zero may reach the base a cycle later than the stop shows in telemetry.
      waitFor([&] { return rig.base->firstZeroAfter(*at).has_value(); }, 1000ms);
      const auto zero = rig.base->firstZeroAfter(*at);
      const auto reason = rig.engine->telemetry()->stopReason;
      minRate = std::min(minRate, cyclesPerSecond(*rig.engine, 300ms));  // still responsive
      if (rig.faultRateHz >= 0) minRate = std::min(minRate, rig.faultRateHz);
      if (!zero)
        wrong = "no zero command reached the base";
      else if (!std::all_of(fault.expect.begin(), fault.expect.end(),
                            [&](auto& part) { return reason.find(part) != std::string::npos; }))
        wrong = "stop reason '" + reason + "'";
      else
        stops.push_back(MsD(zero->wall - *at).count());
    }
    fault.undo(rig);
    if (wrong.empty() && !recover(rig)) wrong = "did not resume after the operator's Resume";
  }
  rig.engine->stop();
  if (wrong.empty() && std::isfinite(minRate) && minRate < kResponsiveHz)
    wrong = "engine rate fell to " + std::to_string(minRate) + " Hz during the fault";

  nlohmann::json row;
  row["fault"] = fault.name;
  row["injections"] = stops.size();
  row["stop_ms"] = percentile(stops, 0.99);
  row["stop_ms_p50"] = percentile(stops, 0.5);
  row["stop_ms_p99"] = percentile(stops, 0.99);
  row["stop_ms_max"] = stops.empty() ? 0.0 : *std::max_element(stops.begin(), stops.end());
  row["min_rate_hz"] = std::isfinite(minRate) ? minRate : 0.0;
  if (!wrong.empty())
    row["outcome"] = "WRONG after " + std::to_string(done) + " injections: " + wrong;
  else if (fault.expect.empty())
    row["outcome"] = "saturated to maxV, no stop (docs/safety.md sec. 2)";
  else
    row["outcome"] = "stopped ('" + fault.expect.back() + "'), resumed by the operator";
  row["ok"] = wrong.empty() && static_cast<int>(stops.size()) == injections;
  return row;
}

}  // namespace

nlohmann::json runFaultsBench(const FaultsBenchOptions& options) {
  nlohmann::json out;
  out["bench"] = "faults";
  addProvenance(out);
  const auto cfg = benchConfig();
  out["config"] = {{"period_ms", MsD(cfg.period).count()},
                   {"device_deadline_ms", MsD(cfg.deviceDeadline).count()},
                   {"camera_deadline_ms", MsD(cfg.cameraDeadline).count()},
                   {"camera_silence_ms", MsD(cfg.cameraSilence).count()},
                   {"odometry_silence_ms", MsD(cfg.odometrySilence).count()},
                   {"odometry_jump_m", cfg.odometryJumpMetres},
                   {"overrun_factor", cfg.overrunFactor}};
  out["rows"] = nlohmann::json::array();
  bool realtime = false;
  for (const auto& f : faultList()) {
    if (!options.only.empty() &&
        std::none_of(options.only.begin(), options.only.end(),
                     [&](const std::string& w) { return f.name.find(w) != std::string::npos; }))
      continue;
    out["rows"].push_back(measure(f, options.injections));
  }
  for (const auto& name : missionFaultNames()) {  // faults in a running mission
    if (!options.only.empty() &&
        std::none_of(options.only.begin(), options.only.end(),
                     [&](const std::string& w) { return name.find(w) != std::string::npos; }))
      continue;
    const HarnessPriority priority;
    out["rows"].push_back(measureMissionFault(name, options.injections));
  }
  {
    Rig probe;  // whether SCHED_FIFO was granted (the bound depends on it, docs/safety.md)
    probe.engine->start();
    std::this_thread::sleep_for(50ms);
    probe.engine->stop();
    realtime = probe.engine->report().realtimeScheduling;
  }
  out["realtime_scheduling"] = realtime;
  out["injections_per_fault"] = options.injections;
  return out;
}

std::vector<std::string> checkFaultsBench(nlohmann::json& out) {
  std::vector<std::string> failed;
  for (const auto& row : out["rows"]) {
    const std::string name = row["fault"];
    if (!row["ok"].get<bool>()) failed.push_back(name + ": " + row["outcome"].get<std::string>());
    if (row["stop_ms_p99"].get<double>() > kBoundMs)
      failed.push_back(name + ": p99 stop " + std::to_string(row["stop_ms_p99"].get<double>()) +
                       " ms > 100 ms");
  }
  if (out["rows"].empty()) failed.push_back("no fault was measured");
  return failed;
}

}  // namespace visnav::bench
