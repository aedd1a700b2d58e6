// Faults outside the engine's own code, on the wall clock (docs/safety.md): a device plugin that
// throws from every call, one that blocks in every call, and a telemetry consumer (the UI
// thread) blocked for 2 s. The engine must keep cycling, stop the robot within its bound, and
// keep its rate while a consumer is stuck. Each has a negative control that must fail the
// measurement.

#include <QtTest>
#include <algorithm>
#include <thread>

#include "visnav/engine/engine.h"
#include "visnav/faults/fault_devices.h"
#include "visnav/faults/wall_wait.h"

using namespace visnav;
using namespace visnav::faults;
using namespace std::chrono_literals;
using MsD = std::chrono::duration<double, std::milli>;
using Mode = FailingPanTilt::Mode;

namespace {

struct Rig {
  std::shared_ptr<FaultBase> base = std::make_shared<FaultBase>();
  std::shared_ptr<FailingPanTilt> panTilt = std::make_shared<FailingPanTilt>();
  std::unique_ptr<engine::Engine> engine;

  explicit Rig(engine::EngineConfig cfg) {
    engine::DeviceSet d;
    d.base = base;
    d.panTilt = panTilt;
    engine = std::make_unique<engine::Engine>(cfg, std::make_shared<hardware::WallClock>(),
                                              std::move(d));
    // An autonomous controller driving forward at 0.2 m/s every cycle.
    engine->addTask("controller", 0ns, [this](const engine::CycleContext&) {
      engine->post(engine::AutonomousMotion{{0.2, 0.0}, false, 0.0, 0.0, "test"});
    });
  }
  ~Rig() {
    panTilt->setMode(Mode::Healthy);  // release a blocked call before the engine goes
    engine->stop();
  }
};

struct Injection {
  double stopMs = -1;  ///< first zero command after the first misbehaving call
  double rateHz = 0;   ///< engine cycles per second while the plugin misbehaves
  QString reason;
};

/// Once the robot moves, switch the pan-tilt plugin to `mode`; measure the stop and the rate.
Injection inject(Rig& rig, Mode mode) {
  Injection r;
  if (!waitFor([&] { return moving(*rig.base); })) return r;
  rig.panTilt->clearMisbehaved();
  rig.panTilt->setMode(mode);
  const auto at = rig.panTilt->waitMisbehaved();
  if (!waitFor([&] { return rig.engine->telemetry()->safeStop; })) return r;
  // One second, not a few cycles: a single stall of the test process (ASan, a loaded CI
  // machine) must not read as the engine slowing down. An engine that waited for the plugin
  // would run at most 1 / (33 ms + deadline) = 12 Hz, far below the bar.
  r.rateHz = cyclesPerSecond(*rig.engine, 1000ms);
  r.reason = QString::fromStdString(rig.engine->telemetry()->stopReason);
  if (const auto zero = rig.base->firstZeroAfter(at)) r.stopMs = MsD(zero->wall - at).count();
  return r;
}

/// The plugin comes back and the operator resumes: the robot drives again.
bool recover(Rig& rig) {
  rig.panTilt->setMode(Mode::Healthy);
  if (!waitFor([&] { return rig.panTilt->blocked() == 0; })) return false;
  std::this_thread::sleep_for(60ms);  // the worker finishes its released call
  rig.engine->post(engine::Resume{});
  return waitFor([&] { return !rig.engine->telemetry()->safeStop && moving(*rig.base); });
}

engine::EngineConfig wallClock(hardware::Duration deviceDeadline) {
  engine::EngineConfig cfg;
  cfg.deviceDeadline = deviceDeadline;
  return cfg;
}

}  // namespace

class TestPluginFaults : public QObject {
  Q_OBJECT

 private slots:
  void throwingPluginStopsAndEngineKeepsCycling() {
    // Every call throws, limits() included (the engine reads limits once, at construction).
    Rig rig(wallClock(250ms));
    rig.engine->start();
    for (int i = 0; i < 3; ++i) {
      const auto r = inject(rig, Mode::Throw);
      qInfo("throwing plugin, injection %d: stop after %.2f ms, %.1f cycles/s while throwing", i,
            r.stopMs, r.rateHz);
      QVERIFY2(r.stopMs >= 0 && r.stopMs <= 34.0, qPrintable(QString::number(r.stopMs)));
      QVERIFY2(r.reason.contains("pantilt-head:") && r.reason.contains("threw: injected failure"),
               qPrintable(r.reason));
      QVERIFY2(r.rateHz > 22.0, qPrintable(QString::number(r.rateHz)));  // 30 Hz nominal
      QVERIFY(!moving(*rig.base));
      QVERIFY(recover(rig));
    }
    QVERIFY(rig.engine->running());
  }

  void healthyPluginDoesNotStopNegativeControl() {
    // The same rig and measurement with a plugin that behaves: no stop is found.
    Rig rig(wallClock(250ms));
    rig.engine->start();
    QVERIFY(waitFor([&] { return moving(*rig.base); }));
    std::this_thread::sleep_for(300ms);
    QVERIFY(!rig.engine->telemetry()->safeStop);
    QVERIFY(!rig.base->firstZeroAfter(Steady::now() - 250ms));
  }

  void blockingPluginStopsWithinItsDeadline() {
    Rig rig(wallClock(50ms));
    rig.engine->start();
    std::vector<double> stops;
    for (int i = 0; i < 3; ++i) {
      const auto r = inject(rig, Mode::Block);
      qInfo(
          "blocking plugin (deadline 50 ms), injection %d: stop after %.2f ms, %.1f cycles/s "
          "while blocked",
          i, r.stopMs, r.rateHz);
      QVERIFY2(r.stopMs >= 0 && r.stopMs <= 100.0, qPrintable(QString::number(r.stopMs)));
      QVERIFY2(r.reason.contains("pantilt-head:") && r.reason.contains("missed its deadline"),
               qPrintable(r.reason));
      QVERIFY2(r.rateHz > 22.0, qPrintable(QString::number(r.rateHz)));
      // Responsive: a Resume while the call is still blocked is refused, not hung.
      rig.engine->post(engine::Resume{});
      QVERIFY(waitFor([&] {
        return QString::fromStdString(rig.engine->telemetry()->stopReason)
            .contains("cannot resume");
      }));
      QVERIFY(!moving(*rig.base));
      QVERIFY(recover(rig));
    }
  }

  void blockingPluginWithLongDeadlineIsSlowerNegativeControl() {
    Rig rig(wallClock(250ms));
    rig.engine->start();
    const auto r = inject(rig, Mode::Block);
    qInfo("blocking plugin (deadline 250 ms): stop after %.2f ms", r.stopMs);
    QVERIFY2(r.stopMs > 100.0, qPrintable(QString::number(r.stopMs)));
  }

  void blockedConsumerDoesNotStallTheEngine() {
    // The UI thread takes a snapshot and is stuck for 2 s (a slot that blocks). The engine must
    // keep its rate, and an e-stop raised meanwhile (signal, hardware button) still acts in
    // the same cycle.
    Rig rig(wallClock(250ms));
    rig.engine->start();
    QVERIFY(waitFor([&] { return moving(*rig.base); }));
    std::atomic<bool> consumerDone{false};
    std::thread consumer([&] {
      const auto held = rig.engine->telemetry();  // holds this snapshot while blocked
      std::this_thread::sleep_for(2s);
      consumerDone = held != nullptr;
    });
    const double rate = cyclesPerSecond(*rig.engine, 1000ms);
    const auto commands = rig.base->commandsBetween(Steady::now() - 1000ms, Steady::now());
    const auto estopAt = Steady::now();
    rig.engine->emergencyStop();
    QVERIFY(waitFor([&] { return rig.engine->telemetry()->emergencyStop; }));
    const auto zero = rig.base->firstZeroAfter(estopAt);
    QVERIFY(!consumerDone);  // all of this happened while the consumer was blocked
    consumer.join();
    QVERIFY(zero);
    const double stopMs = MsD(zero->wall - estopAt).count();
    qInfo(
        "consumer blocked 2 s: %.1f cycles/s, %d commands to the base in 1 s, e-stop after "
        "%.2f ms",
        rate, commands, stopMs);
    QVERIFY2(rate > 27.0, qPrintable(QString::number(rate)));
    QVERIFY2(commands >= 27, qPrintable(QString::number(commands)));
    // Issue 10's bound for every fault stop; one cycle (33 ms) when the machine is idle, but
    // ctest -j2 runs rendered tests beside this one.
    QVERIFY2(stopMs <= 100.0, qPrintable(QString::number(stopMs)));
  }

  void blockOnTheEngineThreadStallsItNegativeControl() {
    // The same 2 s block inside an engine task (a consumer wrongly run in the cycle): the rate
    // measurement sees the stall.
    engine::EngineConfig cfg = wallClock(250ms);
    cfg.overrunFactor = 0;  // only the rate is measured here
    Rig rig(cfg);
    std::atomic<bool> block{false};
    rig.engine->addTask("consumer-in-cycle", 0ns, [&](const engine::CycleContext&) {
      if (block.exchange(false)) std::this_thread::sleep_for(2s);
    });
    rig.engine->start();
    QVERIFY(waitFor([&] { return moving(*rig.base); }));
    block = true;
    std::this_thread::sleep_for(100ms);
    const double rate = cyclesPerSecond(*rig.engine, 1000ms);
    qInfo("2 s block on the engine thread: %.1f cycles/s", rate);
    QVERIFY2(rate < 5.0, qPrintable(QString::number(rate)));
  }
};

QTEST_GUILESS_MAIN(TestPluginFaults)
#include "test_plugin_faults.moc"
