// Fault injection into the engine (docs/safety.md): a camera that freezes inside grab or goes
// silent, odometry that jumps or goes stale, a cycle that overruns. Each must latch a safe stop
// naming the device, within its bound, and resuming needs the operator and the device back.
// Wall-clock runs measure the stop latency with real threads; the rest run lock-step.

#include <QtTest>
#include <algorithm>
#include <thread>

#include "visnav/engine/engine.h"
#include "visnav/faults/fault_devices.h"
#include "visnav/faults/wall_wait.h"

using namespace visnav;
using namespace visnav::faults;
using namespace std::chrono_literals;
using hardware::Time;
using MsD = std::chrono::duration<double, std::milli>;

namespace {

struct Rig {
  std::shared_ptr<FaultBase> base = std::make_shared<FaultBase>();
  std::shared_ptr<FaultCamera> camera = std::make_shared<FaultCamera>("camera-front");
  std::unique_ptr<engine::Engine> engine;
  std::atomic<bool> drive{true};

  Rig(engine::EngineConfig cfg, std::shared_ptr<hardware::Clock> clock) {
    engine::DeviceSet d;
    d.base = base;
    d.cameras.push_back(camera);
    engine = std::make_unique<engine::Engine>(cfg, std::move(clock), std::move(d));
  }
  /// The operator holding "forward" (0.2 m/s) while `drive` is set.
  void holdForward() {
    engine->addTask("operator", 0ns, [this](const engine::CycleContext&) {
      if (drive) engine->post(engine::TeleopTwist{{0.2, 0.0}});
    });
  }
};

/// Freeze the camera once the robot moves; the wall time from the start of the frozen grab to
/// the first zero command the base receives (ms).
double freezeAndMeasure(Rig& rig) {
  if (!waitFor([&] { return moving(*rig.base); })) return -1;
  rig.camera->freezeNextGrab();
  const auto frozenAt = rig.camera->waitFrozen();
  if (!waitFor([&] { return rig.engine->telemetry()->safeStop; })) return -2;
  for (const auto& e : rig.base->log())
    if (e.wall >= frozenAt && e.cmd.v == 0.0) return MsD(e.wall - frozenAt).count();
  return -3;
}

engine::EngineConfig lockStep(double seconds) {
  engine::EngineConfig cfg;
  cfg.stopAfter = hardware::fromSeconds(seconds);
  return cfg;
}

int cycleOf(Time t, const engine::EngineConfig& cfg) {
  return static_cast<int>(std::lround(hardware::toSeconds(t) / hardware::toSeconds(cfg.period)));
}

}  // namespace

class TestStopFaults : public QObject {
  Q_OBJECT

 private slots:
  void frozenCameraStopsWithin100msAndResumesOnlyWhenBack() {
    engine::EngineConfig cfg;
    cfg.cameraDeadline = 50ms;
    Rig rig(cfg, std::make_shared<hardware::WallClock>());
    rig.holdForward();
    rig.engine->start();
    std::vector<double> stops;
    for (int injection = 0; injection < 5; ++injection) {
      const double ms = freezeAndMeasure(rig);
      QVERIFY2(ms >= 0,
               qPrintable(QString("injection %1: no stop measured (%2)").arg(injection).arg(ms)));
      stops.push_back(ms);
      const auto t = rig.engine->telemetry();
      const QString why = QString::fromStdString(t->stopReason);
      QVERIFY2(why.contains("camera-front: grab missed its deadline"), qPrintable(why));

      // The operator resumes while the camera is still frozen: the stop stays latched.
      rig.engine->post(engine::Resume{});
      QVERIFY(waitFor([&] {
        return QString::fromStdString(rig.engine->telemetry()->stopReason)
            .contains("cannot resume");
      }));
      QVERIFY(!moving(*rig.base));
      rig.camera->thaw();  // the camera comes back; nothing moves until the operator resumes
      std::this_thread::sleep_for(150ms);
      QVERIFY(rig.engine->telemetry()->safeStop);
      QVERIFY(!moving(*rig.base));
      rig.engine->post(engine::Resume{});
      QVERIFY2(waitFor([&] { return !rig.engine->telemetry()->safeStop && moving(*rig.base); }),
               rig.engine->telemetry()->stopReason.c_str());
    }
    rig.engine->stop();
    const double worst = *std::max_element(stops.begin(), stops.end());
    qInfo("frozen camera, deadline 50 ms: stop after %.1f %.1f %.1f %.1f %.1f ms (worst %.1f)",
          stops[0], stops[1], stops[2], stops[3], stops[4], worst);
    QVERIFY2(worst <= 100.0, qPrintable(QString::number(worst)));
  }

  void frozenCameraWithLongDeadlineIsSlowerNegativeControl() {
    // The same freeze under a 250 ms deadline takes longer than 100 ms: the bound above comes
    // from the configured camera deadline, and the measurement can fail.
    engine::EngineConfig cfg;
    cfg.cameraDeadline = 250ms;
    Rig rig(cfg, std::make_shared<hardware::WallClock>());
    rig.holdForward();
    rig.engine->start();
    const double ms = freezeAndMeasure(rig);
    rig.camera->thaw();
    rig.engine->stop();
    qInfo("frozen camera, deadline 250 ms: stop after %.1f ms", ms);
    QVERIFY2(ms > 100.0, qPrintable(QString::number(ms)));
  }

  void silentCameraStopsAndStaysStoppedUntilItDelivers() {
    auto cfg = lockStep(4.0);
    cfg.cameraSilence = 200ms;
    Rig rig(cfg, std::make_shared<hardware::SimulatedClock>());
    auto& eng = *rig.engine;
    std::optional<Time> silentFrom;
    eng.addTask("operator", 0ns, [&](const engine::CycleContext& c) {
      if (c.cycle == 30) {
        rig.camera->setSilent(true);  // from the next grab on, the same frame again
        silentFrom = c.now;
      }
      if (c.cycle == 50) eng.post(engine::Resume{});  // camera still silent: refused
      if (c.cycle == 60) rig.camera->setSilent(false);
      if (c.cycle == 70) eng.post(engine::Resume{});
      eng.post(engine::TeleopTwist{{0.2, 0.0}});
    });
    eng.start();
    eng.waitUntilStopped();
    std::optional<Time> firstZero;
    for (const auto& e : rig.base->log()) {
      const int cycle = cycleOf(e.t, cfg);
      if (cycle >= 1 && cycle <= 30) QCOMPARE(e.cmd.v, 0.2);
      if (!firstZero && cycle > 30 && e.cmd.v == 0.0) firstZero = e.t;
      if (firstZero && cycle < 70) QCOMPARE(e.cmd.v, 0.0);     // the refused Resume moved nothing
      if (cycle >= 70 && cycle < 110) QCOMPARE(e.cmd.v, 0.2);  // resumed in that cycle
    }
    QVERIFY(firstZero && silentFrom);
    const double ms = MsD(*firstZero - *silentFrom).count();
    qInfo("silent camera: stopped %.1f ms (clock time) after its last new frame", ms);
    QVERIFY(ms > 200.0 && ms <= 200.0 + 34.0);  // the silence limit, then within one cycle
    QVERIFY(!eng.telemetry()->safeStop);
  }

  void silentCameraMessageNamesDevice() {
    auto cfg = lockStep(1.5);
    cfg.cameraSilence = 200ms;
    Rig rig(cfg, std::make_shared<hardware::SimulatedClock>());
    rig.engine->addTask("freeze", 0ns, [&](const engine::CycleContext& c) {
      if (c.cycle == 5) rig.camera->setSilent(true);
    });
    rig.engine->start();
    rig.engine->waitUntilStopped();
    const QString why = QString::fromStdString(rig.engine->report().stopReason);
    QVERIFY2(why.contains("camera-front: grab delivered no new frame for"), qPrintable(why));
  }

  void odometryJumpStopsInTheSameCycle() {
    auto cfg = lockStep(2.0);
    Rig rig(cfg, std::make_shared<hardware::SimulatedClock>());
    rig.engine->addTask("operator", 0ns, [&](const engine::CycleContext& c) {
      if (c.cycle == 30) rig.base->jump(0.2);  // 0.2 m: below the 0.5 m limit, no stop
      if (c.cycle == 40) rig.base->jump(1.0);  // read at the start of cycle 41
      rig.engine->post(engine::TeleopTwist{{0.2, 0.0}});
    });
    rig.engine->start();
    rig.engine->waitUntilStopped();
    int zeroed = 0;  // the faulted base itself must still receive the zero commands
    for (const auto& e : rig.base->log()) {
      const int cycle = cycleOf(e.t, cfg);
      if (cycle >= 1 && cycle <= 40) QCOMPARE(e.cmd.v, 0.2);
      if (cycle >= 41) {
        QCOMPARE(e.cmd.v, 0.0);
        ++zeroed;
      }
    }
    QVERIFY(zeroed >= 15);
    const QString why = QString::fromStdString(rig.engine->report().stopReason);
    QVERIFY2(why.contains("base: odometry jumped 1.0"), qPrintable(why));
  }

  void resumeFromATaskAfterAJumpDoesNotReportHealthyOdometrySilent() {
    // While the base is faulted (jumped) the engine does not read it; a Resume handled after the
    // tasks (posted by a task, or by another thread meanwhile) must read the base before its
    // silence check, else healthy odometry faults again as silent (found by bench faults'
    // mission rows: "readOdometry delivered no new reading for 669 ms").
    auto cfg = lockStep(2.0);
    cfg.odometrySilence = 100ms;
    Rig rig(cfg, std::make_shared<hardware::SimulatedClock>());
    rig.engine->addTask("operator", 0ns, [&](const engine::CycleContext& c) {
      if (c.cycle == 20) rig.base->jump(1.0);                 // stop at cycle 21
      if (c.cycle == 30) rig.engine->post(engine::Resume{});  // 300 ms later, from a task
      rig.engine->post(engine::TeleopTwist{{0.2, 0.0}});
    });
    rig.engine->start();
    rig.engine->waitUntilStopped();
    int driving = 0;
    for (const auto& e : rig.base->log()) driving += cycleOf(e.t, cfg) > 31 && e.cmd.v == 0.2;
    const QString why = QString::fromStdString(rig.engine->report().stopReason);
    QVERIFY2(why.isEmpty(), qPrintable(why));
    QVERIFY2(driving >= 20, qPrintable(QString::number(driving)));
  }

  void odometryHeadingJumpAcrossPiIsWrapped() {
    auto cfg = lockStep(2.0);
    Rig rig(cfg, std::make_shared<hardware::SimulatedClock>());
    rig.base->setHeading(3.12);
    rig.engine->addTask("operator", 0ns, [&](const engine::CycleContext& c) {
      if (c.cycle == 20) rig.base->jump(0.0, 0.05);  // 3.17 -> -3.11: a 0.05 rad turn, fine
      if (c.cycle == 40) rig.base->jump(0.0, 1.5);   // a 1.5 rad jump: stop
      rig.engine->post(engine::TeleopTwist{{0.2, 0.0}});
    });
    rig.engine->start();
    rig.engine->waitUntilStopped();
    int zeroed = 0;  // the faulted base itself must still receive the zero commands
    for (const auto& e : rig.base->log()) {
      const int cycle = cycleOf(e.t, cfg);
      if (cycle >= 1 && cycle <= 40) QCOMPARE(e.cmd.v, 0.2);
      if (cycle >= 41) {
        QCOMPARE(e.cmd.v, 0.0);
        ++zeroed;
      }
    }
    QVERIFY(zeroed >= 15);
    const QString why = QString::fromStdString(rig.engine->report().stopReason);
    QVERIFY2(why.contains("base: odometry heading jumped 1.5"), qPrintable(why));
  }

  void staleOdometryStops() {
    auto cfg = lockStep(3.0);
    Rig rig(cfg, std::make_shared<hardware::SimulatedClock>());
    const Time staleFrom = 30 * cfg.period;
    rig.base->staleFrom(staleFrom);
    rig.holdForward();
    rig.engine->start();
    rig.engine->waitUntilStopped();
    std::optional<Time> firstZero;
    for (const auto& e : rig.base->log())
      if (!firstZero && e.t > 0ns && e.cmd.v == 0.0) firstZero = e.t;
    QVERIFY2(firstZero, rig.engine->report().stopReason.c_str());
    // The last new reading was the read before staleFrom.
    const double ms = MsD(*firstZero - (staleFrom - cfg.period)).count();
    qInfo("stale odometry: stopped %.1f ms after its last new reading (limit 500 ms)", ms);
    QVERIFY(ms > 500.0 && ms <= 534.0);
    const QString why = QString::fromStdString(rig.engine->report().stopReason);
    QVERIFY2(why.contains("base: readOdometry delivered no new reading"), qPrintable(why));
  }

  void cycleOverrunStopsBeforeActuating() {
    for (const double factor : {3.0, 0.0}) {  // 0 = watchdog off: the negative control
      engine::EngineConfig cfg;
      cfg.period = 20ms;
      cfg.overrunFactor = factor;
      Rig rig(cfg, std::make_shared<hardware::WallClock>());
      std::atomic<bool> overran{false};
      Steady::time_point sleptUntil;
      rig.engine->addTask("controller", 0ns, [&](const engine::CycleContext& c) {
        rig.engine->post(engine::TeleopTwist{{0.2, 0.0}});
        if (c.cycle == 25) {
          std::this_thread::sleep_for(100ms);  // a task stuck for 5 periods
          sleptUntil = Steady::now();
          overran = true;
        }
      });
      rig.engine->start();
      QVERIFY(waitFor([&] { return overran.load(); }));
      std::this_thread::sleep_for(100ms);
      rig.engine->stop();
      std::optional<geometry::Twist2D> afterOverrun;
      for (const auto& e : rig.base->log())
        if (!afterOverrun && e.wall >= sleptUntil) afterOverrun = e.cmd;
      QVERIFY(afterOverrun);
      const QString why = QString::fromStdString(rig.engine->report().stopReason);
      if (factor > 0) {
        QCOMPARE(afterOverrun->v, 0.0);  // the late cycle itself sent zero
        QVERIFY2(why.contains("cycle overrun"), qPrintable(why));
      } else {
        QCOMPARE(afterOverrun->v, 0.2);
        QVERIFY2(why.isEmpty(), qPrintable(why));
      }
    }
  }

  void stuckTaskIsStoppedWhileStillStuck() {
    // A task that blocks for 1 s (a controller stuck in a call): the cycle supervisor sends the
    // zero command from its own thread once the work exceeds overrunFactor x period, while the
    // engine thread is still stuck. Negative control: factor 0, the base keeps its 0.2 m/s.
    for (const double factor : {3.0, 0.0}) {
      engine::EngineConfig cfg;
      cfg.period = 20ms;
      cfg.overrunFactor = factor;
      Rig rig(cfg, std::make_shared<hardware::WallClock>());
      std::atomic<bool> stick{false}, stuckDone{false};
      Steady::time_point stuckAt, stuckUntil;
      rig.engine->addTask("controller", 0ns, [&](const engine::CycleContext&) {
        rig.engine->post(engine::TeleopTwist{{0.2, 0.0}});
        if (stick.exchange(false)) {
          stuckAt = Steady::now();
          std::this_thread::sleep_for(1s);
          stuckUntil = Steady::now();
          stuckDone = true;
        }
      });
      rig.engine->start();
      QVERIFY(waitFor([&] { return moving(*rig.base); }));
      stick = true;
      QVERIFY(waitFor([&] { return stuckDone.load(); }));
      std::this_thread::sleep_for(60ms);
      rig.engine->stop();
      const auto zero = rig.base->firstZeroAfter(stuckAt);
      const QString why = QString::fromStdString(rig.engine->report().stopReason);
      if (factor > 0) {
        QVERIFY(zero);
        const double ms = MsD(zero->wall - stuckAt).count();
        qInfo("task stuck 1 s, limit 60 ms: zero command %.1f ms after it got stuck", ms);
        // The limit runs from the cycle's start; the task got stuck a little later (after the
        // device reads and its post): the zero may come up to that much before 60 ms after it
        // (59.87 ms seen in a CI rehearsal, 58.49 ms under ThreadSanitizer). 55 ms still tells
        // the 60 ms limit from a premature stop (the next factor down, 2 x 20 ms, is 40 ms).
        QVERIFY2(ms >= 55.0 && ms <= 80.0, qPrintable(QString::number(ms)));
        QVERIFY(zero->wall < stuckUntil);  // while the engine thread was still stuck
        QVERIFY2(why.contains("cycle overrun"), qPrintable(why));  // latched once it returned
      } else {
        QVERIFY(!zero || zero->wall >= stuckUntil);
        QVERIFY2(why.isEmpty(), qPrintable(why));
      }
    }
  }
};

QTEST_GUILESS_MAIN(TestStopFaults)
#include "test_stop_faults.moc"
