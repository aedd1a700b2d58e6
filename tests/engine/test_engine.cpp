// The engine loop: e-stop within one cycle, dead-man, explicit resume, the safety stage, the
// multi-rate schedule in clock time, wall-clock pacing under load, clean shutdown.

#include <QtTest>
#include <cmath>
#include <map>
#include <mutex>
#include <thread>

#include "../support/wall_clock_attempts.h"
#include "visnav/engine/engine.h"

using namespace visnav;
using namespace std::chrono_literals;
using hardware::Time;

namespace {

/// A base that records every command it receives with its time.
class RecordingBase final : public hardware::MobileBase {
 public:
  struct Entry {
    Time t;
    geometry::Twist2D cmd;
  };
  std::string name() const override { return "recording-base"; }
  void setTwist(const geometry::Twist2D& cmd, Time t) override {
    std::lock_guard lock(mutex);
    log.push_back({t, cmd});
  }
  hardware::Odometry readOdometry(Time t) override { return {t, {}, {}, false}; }
  hardware::BaseLimits limits() const override { return {}; }
  std::vector<Entry> entries() {
    std::lock_guard lock(mutex);
    return log;
  }

 private:
  std::mutex mutex;
  std::vector<Entry> log;
};

/// A base whose odometry read throws once, at the given call: a transient fault.
class GlitchingBase final : public hardware::MobileBase {
 public:
  explicit GlitchingBase(int failAt) : failAt_(failAt) {}
  std::string name() const override { return "glitching-base"; }
  void setTwist(const geometry::Twist2D& cmd, Time) override { last = cmd; }
  hardware::Odometry readOdometry(Time t) override {
    if (++reads_ == failAt_) throw std::runtime_error("serial frame checksum error");
    return {t, {}, {}, false};
  }
  hardware::BaseLimits limits() const override { return {}; }
  geometry::Twist2D last;

 private:
  int failAt_, reads_ = 0;
};

struct Rig {
  std::shared_ptr<RecordingBase> base = std::make_shared<RecordingBase>();
  std::unique_ptr<engine::Engine> engine;

  explicit Rig(engine::EngineConfig cfg, std::shared_ptr<hardware::Clock> clock =
                                             std::make_shared<hardware::SimulatedClock>()) {
    engine::DeviceSet d;
    d.base = base;
    engine = std::make_unique<engine::Engine>(cfg, std::move(clock), std::move(d));
  }
};

engine::EngineConfig lockStep(double seconds) {
  engine::EngineConfig cfg;
  cfg.stopAfter = hardware::fromSeconds(seconds);
  return cfg;
}

}  // namespace

class TestEngine : public QObject {
  Q_OBJECT

 private slots:
  void emergencyStopZeroesWithinOneCycle() {
    Rig rig(lockStep(2.0));
    auto& eng = *rig.engine;
    std::optional<Time> stopAt;
    eng.addTask("teleop", 0ns, [&](const engine::CycleContext& c) {
      eng.post(engine::TeleopTwist{{0.3, 0.2}});
      if (c.cycle == 10) {
        stopAt = c.now;
        eng.emergencyStop();
      }
    });
    eng.start();
    eng.waitUntilStopped();
    QVERIFY(stopAt);
    int moving = 0;
    for (const auto& e : rig.base->entries()) {
      if (e.t < *stopAt) {
        if (e.t > 0ns) {
          QCOMPARE(e.cmd.v, 0.3);
          ++moving;
        }
      } else {
        QCOMPARE(e.cmd.v, 0.0);  // the very cycle the stop was raised in, and every later one
        QCOMPARE(e.cmd.omega, 0.0);
      }
    }
    QVERIFY(moving >= 8);
    const auto t = eng.telemetry();
    QVERIFY(t->emergencyStop);
    QCOMPARE(QString::fromStdString(t->stopReason), QString("emergency stop"));
  }

  void resumeNeedsExplicitActionAndFreshInput() {
    Rig rig(lockStep(3.0));
    auto& eng = *rig.engine;
    eng.addTask("operator", 0ns, [&](const engine::CycleContext& c) {
      if (c.cycle == 5) eng.emergencyStop();
      if (c.cycle < 40) eng.post(engine::TeleopTwist{{0.2, 0.0}});  // keys still held
      if (c.cycle == 45) eng.post(engine::Resume{});
      if (c.cycle >= 60) eng.post(engine::TeleopTwist{{0.1, 0.0}});
    });
    eng.start();
    eng.waitUntilStopped();
    const auto log = rig.base->entries();
    const double period = hardware::toSeconds(eng.config().period);
    for (const auto& e : log) {
      const int cycle = static_cast<int>(std::lround(hardware::toSeconds(e.t) / period));
      if (cycle >= 5 && cycle < 60) QCOMPARE(e.cmd.v, 0.0);  // held keys do not restart it
      if (cycle >= 60 && cycle < 90) QCOMPARE(e.cmd.v, 0.1);
    }
    QVERIFY(!eng.telemetry()->emergencyStop);
  }

  void autonomousMotionYieldsToTeleopAndLapses() {
    // A controller's AutonomousMotion drives the base; the operator's teleop overrides it while
    // held; it lapses after the dead-man; an e-stop zeroes it and held commands do not restart.
    Rig rig(lockStep(4.0));
    auto& eng = *rig.engine;
    eng.addTask("controller", 0ns, [&](const engine::CycleContext& c) {
      if (c.cycle < 60 || (c.cycle >= 90 && c.cycle < 110))
        eng.post(engine::AutonomousMotion{{0.3, 0.1}, false, 0, 0, "mission: homing"});
      if (c.cycle >= 20 && c.cycle < 30) eng.post(engine::TeleopTwist{{-0.1, 0.0}});
      if (c.cycle == 100) eng.emergencyStop();
    });
    eng.start();
    eng.waitUntilStopped();
    const double period = hardware::toSeconds(eng.config().period);
    const int deadManCycles =
        static_cast<int>(std::ceil(hardware::toSeconds(eng.config().deadManTimeout) / period));
    int autonomous = 0, teleop = 0;
    for (const auto& e : rig.base->entries()) {
      const int cycle = static_cast<int>(std::lround(hardware::toSeconds(e.t) / period));
      if (cycle >= 2 && cycle < 20) {
        QCOMPARE(e.cmd.v, 0.3);
        ++autonomous;
      }
      if (cycle >= 21 && cycle < 30) {
        QCOMPARE(e.cmd.v, -0.1);  // the operator overrides
        ++teleop;
      }
      if (cycle >= 30 + deadManCycles + 1 && cycle < 60) QCOMPARE(e.cmd.v, 0.3);
      if (cycle >= 61 + deadManCycles && cycle < 90) QCOMPARE(e.cmd.v, 0.0);  // lapsed
      if (cycle >= 100) QCOMPARE(e.cmd.v, 0.0);  // e-stop, still posted commands ignored
    }
    QVERIFY(autonomous >= 15);
    QVERIFY(teleop >= 8);
    QVERIFY(!eng.telemetry()->autonomyActive);
  }

  void taskSafeStopLatchesUntilResume() {
    // A task that finds a sensor fault posts SafeStop: the base gets zero from that very cycle
    // on, telemetry names the reason, held keys do not restart it, and only Resume clears it.
    for (const int resumeAt : {-1, 50}) {
      Rig rig(lockStep(3.0));
      auto& eng = *rig.engine;
      eng.addTask("operator", 0ns, [&](const engine::CycleContext& c) {
        eng.post(engine::TeleopTwist{{0.2, 0.0}});  // keys held the whole time
        if (c.cycle == 10) eng.post(engine::SafeStop{"camera 'omni': image is 320x240"});
        if (int(c.cycle) == resumeAt) eng.post(engine::Resume{});
      });
      eng.start();
      eng.waitUntilStopped();
      const double period = hardware::toSeconds(eng.config().period);
      int movingBefore = 0, movingAfter = 0;
      for (const auto& e : rig.base->entries()) {
        const int cycle = static_cast<int>(std::lround(hardware::toSeconds(e.t) / period));
        if (cycle < 10 && e.cmd.v == 0.2) ++movingBefore;
        if (cycle >= 10 && (resumeAt < 0 || cycle <= resumeAt))
          QCOMPARE(e.cmd.v, 0.0);  // the posting cycle included
        if (resumeAt >= 0 && cycle > resumeAt + 1 && cycle < 89 && e.cmd.v == 0.2) ++movingAfter;
      }
      QCOMPARE(movingBefore, 10);  // negative control: it was moving before the fault
      const auto t = eng.telemetry();
      if (resumeAt < 0) {
        QVERIFY(t->safeStop);
        QCOMPARE(QString::fromStdString(t->stopReason),
                 QString("safe stop: camera 'omni': image is 320x240"));
      } else {
        QVERIFY(!t->safeStop);
        QVERIFY(t->stopReason.empty());
        QVERIFY(movingAfter >= 30);  // the keys still held count as fresh input after Resume
      }
    }
  }

  void resumeClearsTransientDeviceFault() {
    auto base = std::make_shared<GlitchingBase>(10);
    engine::DeviceSet d;
    d.base = base;
    engine::Engine eng(lockStep(3.0), std::make_shared<hardware::SimulatedClock>(), std::move(d));
    bool sawFault = false;
    eng.addTask("operator", 0ns, [&](const engine::CycleContext& c) {
      if (c.cycle == 20) {
        sawFault = eng.telemetry()->safeStop;
        eng.post(engine::Resume{});
      }
      eng.post(engine::TeleopTwist{{0.25, 0.0}});
    });
    eng.start();
    eng.waitUntilStopped();
    QVERIFY(sawFault);  // latched by the glitch
    const auto t = eng.telemetry();
    QVERIFY2(!t->safeStop, t->stopReason.c_str());  // the explicit Resume cleared it
    QCOMPARE(t->devices.at(0).state, engine::DeviceState::Ok);
    QCOMPARE(base->last.v, 0.0);  // zeroed on shutdown
    QVERIFY(eng.report().stopReason.empty());
  }

  void deadManZeroesTwistAfter250ms() {
    Rig rig(lockStep(2.0));
    auto& eng = *rig.engine;
    std::optional<Time> last;
    eng.addTask("teleop", 0ns, [&](const engine::CycleContext& c) {
      if (c.now < 500ms) {
        eng.post(engine::TeleopTwist{{0.4, 0.0}});
        last = c.now;
      }
    });
    eng.start();
    eng.waitUntilStopped();
    QVERIFY(last);
    const Time received = *last;  // a task's commands act in its own cycle
    for (const auto& e : rig.base->entries()) {
      if (e.t >= received && e.t <= received + 250ms) QCOMPARE(e.cmd.v, 0.4);
      if (e.t > received + 250ms) QCOMPARE(e.cmd.v, 0.0);
    }
    QVERIFY(!eng.telemetry()->teleopActive);
  }

  void safetyStageSaturatesAndRefusesNonFinite() {
    Rig rig(lockStep(1.0));
    auto& eng = *rig.engine;
    const hardware::BaseLimits lim;
    // over the limit (within outOfRangeFactor x it: saturated), then NaN (refused, latched);
    // beyond the factor is tests/reliability outOfRangeCommandIsAFault
    eng.addTask("controller", 0ns, [&](const engine::CycleContext& c) {
      const double v = c.cycle < 10 ? 3.0 * lim.maxV : std::nan("");
      eng.post(engine::TeleopTwist{{v, -3.0 * lim.maxOmega}});
    });
    eng.start();
    eng.waitUntilStopped();
    QVERIFY(rig.base->entries().size() >= 10);
    QCOMPARE(rig.base->entries()[5].cmd.v, lim.maxV);
    QCOMPARE(rig.base->entries()[5].cmd.omega, -lim.maxOmega);
    for (const auto& e : rig.base->entries()) {
      QVERIFY(std::isfinite(e.cmd.v) && std::isfinite(e.cmd.omega));
      QVERIFY(std::abs(e.cmd.v) <= lim.maxV && std::abs(e.cmd.omega) <= lim.maxOmega);
    }
    const auto t = eng.telemetry();
    QVERIFY(t->safeStop);
    QVERIFY2(QString::fromStdString(t->stopReason).contains("non-finite twist"),
             qPrintable(QString::fromStdString(t->stopReason)));
  }

  void multiRateScheduleRunsInClockTime() {
    Rig rig(lockStep(3.0));
    auto& eng = *rig.engine;
    int every = 0, tenHz = 0, twoHz = 0;
    std::vector<Time> tenHzTimes;
    eng.addTask("every", 0ns, [&](const engine::CycleContext&) { ++every; });
    eng.addTask("10Hz", 100ms, [&](const engine::CycleContext& c) {
      ++tenHz;
      tenHzTimes.push_back(c.now);
    });
    eng.addTask("2Hz", 500ms, [&](const engine::CycleContext&) { ++twoHz; });
    eng.start();
    eng.waitUntilStopped();
    QCOMPARE(every, 90);  // 3 s at 30 Hz
    QCOMPARE(twoHz, 6);
    QCOMPARE(tenHz, 30);
    for (std::size_t i = 1; i < tenHzTimes.size(); ++i) {
      const auto gap = tenHzTimes[i] - tenHzTimes[i - 1];
      QVERIFY(gap >= 66ms && gap <= 134ms);  // on the 33.3 ms grid, never bunched
    }
  }

  void taskProductsReachTelemetryAndStay() {
    // A 2 Hz producer and a per-cycle consumer: the consumer sees the producer's latest value in
    // every cycle after the first production, and telemetry carries it between productions.
    Rig rig(lockStep(1.0));
    auto& eng = *rig.engine;
    int produced = 0, seenByConsumer = 0, missing = 0;
    eng.addTask("producer", 500ms, [&](const engine::CycleContext& c) {
      c.products.put("count", std::make_shared<const int>(++produced));
    });
    eng.addTask("consumer", 0ns, [&](const engine::CycleContext& c) {
      const auto v = c.products.get<int>("count");
      if (!v)
        ++missing;
      else
        seenByConsumer = *v;
      QVERIFY(!c.products.get<double>("count"));  // wrong type reads as absent, never throws
    });
    eng.start();
    eng.waitUntilStopped();
    QCOMPARE(produced, 2);
    QCOMPARE(seenByConsumer, 2);
    QCOMPARE(missing, 0);  // the producer ran first in cycle 0 and its value stayed
    const auto t = eng.telemetry();
    QVERIFY(t->products.get<int>("count"));
    QCOMPARE(*t->products.get<int>("count"), 2);
  }

  void wallClockPeriodUnderLoad() {
    // 20 ms of synthetic work in every 33.3 ms cycle; the period's p99 error stays <= 5 ms.
    // 10 s = 300 cycles, so that p99 is a percentile: over 90 cycles (3 s) it was the single
    // worst period, and one 7.9 ms hiccup beside a rendering test failed a CI rehearsal.
    // Up to three attempts: a CI run alone on the machine (RUN_SERIAL) once read 10.1 ms with
    // a cycle lost to a stall of the machine, where this machine reads 0.02-2 ms. An engine
    // that slept a period after its work (53 ms) or drifted would miss every attempt.
    const QString miss = testing::holdsInOneOf(3, [] {
      engine::EngineConfig cfg;
      cfg.stopAfter = 10s;
      Rig rig(cfg, std::make_shared<hardware::WallClock>());
      auto& eng = *rig.engine;
      eng.addTask("load", 0ns, [](const engine::CycleContext&) {
        const auto until = std::chrono::steady_clock::now() + 20ms;
        volatile double x = 0;
        while (std::chrono::steady_clock::now() < until) x = x + 1.0;
      });
      eng.start();
      eng.waitUntilStopped();
      const auto r = eng.report();
      const QString line = QString::asprintf(
          "%llu cycles, mean period %.3f ms, p99 period error %.3f ms, mean "
          "cycle %.2f ms, SCHED_FIFO %s",
          static_cast<unsigned long long>(r.cycles), r.meanPeriodMs, r.p99PeriodErrorMs,
          r.meanCycleMs, r.realtimeScheduling ? "yes" : "no");
      qInfo("wall clock: %s", qPrintable(line));
      const bool holds = r.cycles >= 295 && r.cycles <= 301 && r.meanCycleMs >= 19.5 &&
                         r.p99PeriodErrorMs <= 5.0 && std::abs(r.meanPeriodMs - 33.333) < 1.0;
      return holds ? QString() : line;
    });
    QVERIFY2(miss.isEmpty(), qPrintable(miss));
  }

  void taskTimeIsTheTasksShareOfTheCycle() {
    // A 5 ms task: the telemetry's taskMs holds it, and the cycle's work is at least that.
    engine::EngineConfig cfg;
    cfg.stopAfter = 1s;
    Rig rig(cfg);
    auto& eng = *rig.engine;
    std::shared_ptr<const engine::Telemetry> t;  // the previous cycle's, read while running
    eng.addTask("load", 0ns, [&](const engine::CycleContext& c) {
      std::this_thread::sleep_for(5ms);
      if (c.cycle == 10) t = eng.telemetry();
    });
    eng.start();
    eng.waitUntilStopped();
    QVERIFY(t);
    qInfo("cycle %.2f ms, tasks %.2f ms", t->cycleMs, t->taskMs);
    QVERIFY2(t->taskMs >= 5.0 && t->taskMs < 50.0, qPrintable(QString::number(t->taskMs)));
    QVERIFY(t->cycleMs >= t->taskMs);
    // Control: an engine without the load spends well under 5 ms in its tasks.
    Rig idle(cfg);
    std::shared_ptr<const engine::Telemetry> quiet;
    idle.engine->addTask("probe", 0ns, [&](const engine::CycleContext& c) {
      if (c.cycle == 10) quiet = idle.engine->telemetry();
    });
    idle.engine->start();
    idle.engine->waitUntilStopped();
    QVERIFY(quiet && quiet->taskMs < 1.0);
  }

  void lockStepWaitsAreNotTaskTime() {
    // A 2 ms task of work and an 8 ms lock-step wait (localization collecting its job): taskMs
    // holds the work, waitMs the wait, cycleMs both. The control: the same 8 ms declared as work
    // lands in taskMs.
    for (const auto kind : {engine::TaskKind::LockStepWait, engine::TaskKind::Work}) {
      Rig rig(lockStep(1.0));
      auto& eng = *rig.engine;
      std::shared_ptr<const engine::Telemetry> t;
      eng.addTask("work", 0ns, [&](const engine::CycleContext& c) {
        std::this_thread::sleep_for(2ms);
        if (c.cycle == 10) t = eng.telemetry();
      });
      eng.addTask(
          "collect", 0ns, [](const engine::CycleContext&) { std::this_thread::sleep_for(8ms); },
          kind);
      eng.start();
      eng.waitUntilStopped();
      QVERIFY(t);
      qInfo("kind %d: cycle %.2f ms, tasks %.2f ms, waits %.2f ms", int(kind), t->cycleMs,
            t->taskMs, t->waitMs);
      QVERIFY(t->cycleMs >= t->taskMs + t->waitMs);
      if (kind == engine::TaskKind::LockStepWait) {
        QVERIFY2(t->taskMs >= 2.0 && t->taskMs < 8.0, qPrintable(QString::number(t->taskMs)));
        QVERIFY2(t->waitMs >= 8.0, qPrintable(QString::number(t->waitMs)));
      } else {
        QVERIFY2(t->taskMs >= 10.0, qPrintable(QString::number(t->taskMs)));
        QCOMPARE(t->waitMs, 0.0);
      }
    }
  }

  void reportSplitsTheTaskTimeByTask() {
    // Which task costs the cycle: a 5 ms task every cycle, a 2 ms one at a third of the rate and
    // an idle one, each with its own runs and percentiles in the engine's report.
    engine::EngineConfig cfg;
    cfg.stopAfter = 1s;
    Rig rig(cfg);
    auto& eng = *rig.engine;
    eng.addTask("slow", 0ns, [](const engine::CycleContext&) { std::this_thread::sleep_for(5ms); });
    eng.addTask("sometimes", 100ms,
                [](const engine::CycleContext&) { std::this_thread::sleep_for(2ms); });
    eng.addTask("idle", 0ns, [](const engine::CycleContext&) {});
    eng.start();
    eng.waitUntilStopped();
    const auto report = eng.report();
    std::map<std::string, engine::TaskTiming> by;
    for (const auto& t : report.tasks) by[t.name] = t;
    QVERIFY(by.count("slow") && by.count("sometimes") && by.count("idle"));
    qInfo(
        "%llu cycles: slow %llu runs p95 %.2f ms, sometimes %llu runs p95 %.2f ms, idle p95 %.3f "
        "ms",
        (unsigned long long)report.cycles, (unsigned long long)by["slow"].runs, by["slow"].p95Ms,
        (unsigned long long)by["sometimes"].runs, by["sometimes"].p95Ms, by["idle"].p95Ms);
    QCOMPARE(by["slow"].runs, report.cycles);
    QCOMPARE(by["sometimes"].runs, std::uint64_t(10));  // 1 s at 10 Hz
    QVERIFY2(by["slow"].medianMs >= 5.0 && by["slow"].p95Ms < 50.0,
             qPrintable(QString::number(by["slow"].p95Ms)));
    QVERIFY(by["sometimes"].medianMs >= 2.0 && by["sometimes"].medianMs < by["slow"].medianMs);
    QVERIFY(by["slow"].maxMs >= by["slow"].p95Ms && by["slow"].p95Ms >= by["slow"].medianMs);
    QVERIFY2(by["idle"].p95Ms < 1.0, qPrintable(QString::number(by["idle"].p95Ms)));
  }

  void cleanShutdown() {
    engine::EngineConfig cfg;  // no stopAfter: runs until told
    Rig rig(cfg, std::make_shared<hardware::WallClock>());
    auto& eng = *rig.engine;
    eng.addTask("teleop", 0ns, [&](const engine::CycleContext&) {
      eng.post(engine::TeleopTwist{{0.2, 0.0}});
    });
    eng.start();
    QTRY_VERIFY_WITH_TIMEOUT(eng.telemetry()->cycle > 5, 2000);
    QVERIFY(eng.running());
    const auto t0 = std::chrono::steady_clock::now();
    eng.stop();
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    QVERIFY2(ms < 100.0, qPrintable(QString::number(ms)));
    QVERIFY(!eng.running());
    const auto log = rig.base->entries();
    QVERIFY(!log.empty());
    QCOMPARE(log.back().cmd.v, 0.0);  // actuators zeroed on the way out
    QCOMPARE(eng.telemetry()->commandedTwist.v, 0.0);
  }

  void shutdownCommandEndsLoop() {
    engine::EngineConfig cfg;
    Rig rig(cfg);
    auto& eng = *rig.engine;
    eng.addTask("quit", 0ns, [&](const engine::CycleContext& c) {
      if (c.cycle == 20) eng.post(engine::Shutdown{});
    });
    eng.start();
    eng.waitUntilStopped();
    QCOMPARE(eng.report().cycles, std::uint64_t(21));  // cycle 20 completes, then the loop ends
  }

  void telemetrySnapshotsAreImmutable() {
    Rig rig(lockStep(0.5));
    auto& eng = *rig.engine;
    eng.start();
    QTRY_VERIFY_WITH_TIMEOUT(!eng.running(), 5000);
    eng.waitUntilStopped();
    const auto held = eng.telemetry();
    const auto cycle = held->cycle;
    Rig rig2(lockStep(0.5));
    rig2.engine->start();
    rig2.engine->waitUntilStopped();
    QCOMPARE(held->cycle, cycle);
    QCOMPARE(eng.telemetry().get(), held.get());
  }
};

QTEST_GUILESS_MAIN(TestEngine)
#include "test_engine.moc"
