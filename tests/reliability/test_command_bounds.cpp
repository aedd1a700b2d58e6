// Property test of the safety stage (docs/safety.md, guarantee 2): thousands of random and
// adversarial controller outputs (NaN, +-inf, huge, denormal, just past the limits, sign flips)
// go through the engine; every command the fake actuators received must be finite, within the
// velocity and pan-tilt rate limits, and within the acceleration limits.

#include <QtTest>
#include <cmath>
#include <limits>
#include <random>

#include "visnav/engine/engine.h"
#include "visnav/faults/fault_devices.h"

using namespace visnav;
using namespace visnav::faults;
using namespace std::chrono_literals;

namespace {

constexpr double kMaxLinearAccel = 1.0, kMaxAngularAccel = 3.0, kMaxPanTiltAccel = 4.0;

/// A controller output: mostly plausible, sometimes adversarial.
double adversarial(std::mt19937_64& rng, double limit) {
  std::uniform_real_distribution<double> u(-3.0 * limit, 3.0 * limit);
  const int kind = static_cast<int>(rng() % 40);
  const double sign = rng() % 2 ? 1.0 : -1.0;
  switch (kind) {
    case 0:
      return std::numeric_limits<double>::quiet_NaN();
    case 1:
      return sign * std::numeric_limits<double>::infinity();
    case 2:
      return sign * std::numeric_limits<double>::max();
    case 3:
      return sign * 1e300;
    case 4:
      return sign * std::numeric_limits<double>::denorm_min();
    case 5:
      return -std::numeric_limits<double>::signaling_NaN();
    default:
      break;
  }
  if (kind < 12) return sign * limit;                  // exactly at the limit
  if (kind < 16) return sign * limit * (1.0 + 1e-12);  // just past it
  if (kind < 20) return 0.0;
  return u(rng);
}

struct Violations {
  int count = 0;
  std::string first;
  void add(const std::string& what) {
    if (count++ == 0) first = what;
  }
};

/// Whether `cur` may follow `prev` under acceleration limit `a` over dt seconds: slowing down
/// (towards zero, same sign) and stopping are always allowed.
bool accelerationOk(double prev, double cur, double a, double dt) {
  if (cur == 0.0 || (cur * prev > 0 && std::abs(cur) <= std::abs(prev))) return true;
  return std::abs(cur - prev) <= a * dt + 1e-9;
}

void checkValue(Violations& v, const char* name, double prev, double cur, double limit,
                double accel, double dt, double t) {
  const auto where =
      std::string(name) + " at t " + std::to_string(t) + " s: " + std::to_string(cur);
  if (!std::isfinite(cur)) return v.add(where + " is not finite");
  if (std::abs(cur) > limit) return v.add(where + " exceeds " + std::to_string(limit));
  if (!accelerationOk(prev, cur, accel, dt))
    v.add(where + " after " + std::to_string(prev) + " exceeds the acceleration limit");
}

/// Checks a sequence of (time, v, omega) and (time, pan, tilt) as the actuators received it.
Violations check(const std::vector<TwistEntry>& twists, const std::vector<RateEntry>& rates,
                 const hardware::BaseLimits& bl, const hardware::PanTiltLimits& pl,
                 double nominalDt) {
  Violations v;
  geometry::Twist2D prev;
  std::optional<hardware::Time> prevT;
  for (const auto& e : twists) {
    const double dt = prevT ? hardware::toSeconds(e.t - *prevT) : nominalDt;
    const double t = hardware::toSeconds(e.t);
    checkValue(v, "v", prev.v, e.cmd.v, bl.maxV, kMaxLinearAccel, dt, t);
    checkValue(v, "omega", prev.omega, e.cmd.omega, bl.maxOmega, kMaxAngularAccel, dt, t);
    prev = e.cmd;
    prevT = e.t;
  }
  double pan = 0, tilt = 0;
  prevT.reset();
  for (const auto& e : rates) {
    const double dt = prevT ? hardware::toSeconds(e.t - *prevT) : nominalDt;
    const double t = hardware::toSeconds(e.t);
    checkValue(v, "pan rate", pan, e.pan, pl.maxPanRate, kMaxPanTiltAccel, dt, t);
    checkValue(v, "tilt rate", tilt, e.tilt, pl.maxTiltRate, kMaxPanTiltAccel, dt, t);
    pan = e.pan;
    tilt = e.tilt;
    prevT = e.t;
  }
  return v;
}

struct Run {
  std::vector<TwistEntry> twists;
  std::vector<RateEntry> rates;
  std::vector<TwistEntry> posted;  ///< what the controller asked for (negative control)
  std::vector<RateEntry> postedRates;
  int stops = 0, resumes = 0, saturated = 0;
};

Run runAdversarial(std::uint64_t seed, int cycles) {
  Run run;
  auto base = std::make_shared<FaultBase>();
  auto head = std::make_shared<RecordingPanTilt>();
  engine::EngineConfig cfg;
  cfg.stopAfter = cycles * cfg.period;
  cfg.maxLinearAccel = kMaxLinearAccel;
  cfg.maxAngularAccel = kMaxAngularAccel;
  cfg.maxPanTiltAccel = kMaxPanTiltAccel;
  engine::DeviceSet d;
  d.base = base;
  d.panTilt = head;
  engine::Engine eng(cfg, std::make_shared<hardware::SimulatedClock>(), std::move(d));
  std::mt19937_64 rng(seed);
  const auto bl = base->limits();
  const auto pl = head->limits();
  bool wasStopped = false;
  // A controller's output is held for a while (so the limits are reached), with one-off spikes.
  geometry::Twist2D target;
  double panTarget = 0, tiltTarget = 0;
  eng.addTask("controller", 0ns, [&](const engine::CycleContext& c) {
    // The engine's own state as of the previous cycle: resume after a latched stop.
    const bool stopped = eng.telemetry()->safeStop;
    if (stopped && !wasStopped) ++run.stops;
    wasStopped = stopped;
    if (stopped && rng() % 3 == 0) {
      eng.post(engine::Resume{});
      ++run.resumes;
    }
    if (rng() % 20 == 0) {
      target = {adversarial(rng, bl.maxV), adversarial(rng, bl.maxOmega)};
      panTarget = adversarial(rng, pl.maxPanRate);
      tiltTarget = adversarial(rng, pl.maxTiltRate);
    }
    const bool spike = rng() % 50 == 0;
    const geometry::Twist2D cmd =
        spike ? geometry::Twist2D{adversarial(rng, bl.maxV), adversarial(rng, bl.maxOmega)}
              : target;
    const double pan = spike ? adversarial(rng, pl.maxPanRate) : panTarget;
    const double tilt = spike ? adversarial(rng, pl.maxTiltRate) : tiltTarget;
    eng.post(engine::TeleopTwist{cmd});
    eng.post(engine::PanTiltRates{pan, tilt});
    run.posted.push_back({c.now, {}, cmd});
    run.postedRates.push_back({c.now, pan, tilt});
  });
  eng.start();
  eng.waitUntilStopped();
  run.twists = base->log();
  run.rates = head->log();
  for (const auto& e : run.twists)
    if (std::abs(e.cmd.v) == bl.maxV || std::abs(e.cmd.omega) == bl.maxOmega) ++run.saturated;
  return run;
}

}  // namespace

class TestCommandBounds : public QObject {
  Q_OBJECT

 private slots:
  void adversarialCommandsNeverLeaveTheLimits() {
    const double dt = hardware::toSeconds(engine::EngineConfig{}.period);
    int total = 0;
    for (const std::uint64_t seed : {1u, 2u, 3u}) {
      const Run run = runAdversarial(seed, 2000);
      const auto v = check(run.twists, run.rates, {}, {}, dt);
      qInfo(
          "seed %llu: %zu base and %zu pan-tilt commands, %d latched stops, %d resumes, "
          "%d at a velocity limit, %d violations",
          static_cast<unsigned long long>(seed), run.twists.size(), run.rates.size(), run.stops,
          run.resumes, run.saturated, v.count);
      QVERIFY2(v.count == 0, v.first.c_str());
      QVERIFY(run.twists.size() >= 2000 && run.rates.size() >= 2000);
      QVERIFY(run.stops >= 10);      // the non-finite outputs were caught (and latched)
      QVERIFY(run.saturated >= 20);  // and commands did reach the limits, not only zero
      // Negative control: the controller's raw outputs break the same checks.
      const auto raw = check(run.posted, run.postedRates, {}, {}, dt);
      QVERIFY2(raw.count > 100, qPrintable(QString::number(raw.count)));
      total += static_cast<int>(run.twists.size());
    }
    QVERIFY(total >= 6000);
  }

  void accelerationLimitRampsAndStopsAtOnce() {
    // A step to 0.5 m/s ramps at 1 m/s^2 (1/30 m/s per cycle); releasing stops at once.
    auto base = std::make_shared<FaultBase>();
    engine::EngineConfig cfg;
    cfg.stopAfter = 60 * cfg.period;
    cfg.maxLinearAccel = kMaxLinearAccel;
    engine::DeviceSet d;
    d.base = base;
    engine::Engine eng(cfg, std::make_shared<hardware::SimulatedClock>(), std::move(d));
    eng.addTask("step", 0ns, [&](const engine::CycleContext& c) {
      if (c.cycle < 40) eng.post(engine::TeleopTwist{{5.0, 0.0}});  // saturated to 0.5 first
      if (c.cycle == 40) eng.emergencyStop();
    });
    eng.start();
    eng.waitUntilStopped();
    const auto log = base->log();
    QVERIFY(log.size() >= 41);
    QVERIFY(std::abs(log[0].cmd.v - 1.0 / 30.0) < 1e-6);  // dt of the first cycle = one period
    QVERIFY(std::abs(log[9].cmd.v - 10.0 / 30.0) < 1e-6);
    QCOMPARE(log[20].cmd.v, 0.5);  // reached maxV after 15 cycles
    QCOMPARE(log[40].cmd.v, 0.0);  // the e-stop is not ramped
  }

  void outOfRangeCommandIsAFault() {
    // Within outOfRangeFactor x the limit a command is saturated; beyond it the controller is
    // faulty: safe stop in the same cycle, with a reason naming the component. Factor 0
    // (saturate always) is the negative control.
    struct Case {
      double factor, v, pan;
      bool stops;
      const char* reason;
    };
    const double maxV = hardware::BaseLimits{}.maxV;
    const double maxPan = hardware::PanTiltLimits{}.maxPanRate;
    for (const Case& k : {Case{10, 9.9 * maxV, 0.0, false, ""},
                          Case{10, 10.1 * maxV, 0.0, true, "out-of-range linear velocity"},
                          Case{10, 0.1, 10.5 * maxPan, true, "out-of-range pan rate"},
                          Case{0, 1e6, 1e6, false, ""}}) {
      auto base = std::make_shared<FaultBase>();
      auto head = std::make_shared<RecordingPanTilt>();
      engine::EngineConfig cfg;
      cfg.stopAfter = 20 * cfg.period;
      cfg.outOfRangeFactor = k.factor;
      engine::DeviceSet d;
      d.base = base;
      d.panTilt = head;
      engine::Engine eng(cfg, std::make_shared<hardware::SimulatedClock>(), std::move(d));
      eng.addTask("controller", 0ns, [&](const engine::CycleContext& c) {
        eng.post(engine::TeleopTwist{{c.cycle < 10 ? 0.1 : k.v, 0.0}});
        eng.post(engine::PanTiltRates{c.cycle < 10 ? 0.0 : k.pan, 0.0});
      });
      eng.start();
      eng.waitUntilStopped();
      const auto t = eng.telemetry();
      const auto log = base->log();
      qInfo("factor %.0f, v %.3g, pan %.3g: stop %d (%s), last v %.3f", k.factor, k.v, k.pan,
            int(t->safeStop), t->stopReason.c_str(), log[15].cmd.v);
      QCOMPARE(t->safeStop, k.stops);
      QVERIFY(log.size() >= 20);
      QCOMPARE(log[9].cmd.v, 0.1);
      if (k.stops) {
        QVERIFY2(t->stopReason.find(k.reason) != std::string::npos, t->stopReason.c_str());
        // the faulty command's own cycle sends its device zero (the base is actuated before the
        // pan-tilt, so a pan-tilt fault reaches the base one cycle later)
        const bool panFault = k.pan != 0.0;
        QCOMPARE(head->log()[10].pan, 0.0);
        QCOMPARE(log[panFault ? 11 : 10].cmd.v, 0.0);
        QCOMPARE(log[15].cmd.v, 0.0);  // latched (the last entry is the shutdown's zero)
      } else {
        QCOMPARE(log[10].cmd.v, std::min(k.v, maxV));  // saturated
        QCOMPARE(log[15].cmd.v, std::min(k.v, maxV));
      }
    }
  }
};

QTEST_GUILESS_MAIN(TestCommandBounds)
#include "test_command_bounds.moc"
