// The BehaviourTask adapter: the arbiter's winner reaches the base through the engine as
// AutonomousMotion (after the safety stage), the decision is published under "navigation", a
// non-finite layer output latches a safe stop naming the layer, and disabling the task lets the
// dead-man stop the base.

#include <QtTest>
#include <cmath>
#include <limits>
#include <mutex>

#include "behaviour_task.h"
#include "visnav/hardware/clock.h"

using namespace visnav;
using namespace std::chrono_literals;

namespace {

class LastCommandBase final : public hardware::MobileBase {
 public:
  std::string name() const override { return "base"; }
  void setTwist(const geometry::Twist2D& cmd, hardware::Time t) override {
    std::lock_guard lock(mutex_);
    log_.emplace_back(hardware::toSeconds(t), cmd);
  }
  hardware::Odometry readOdometry(hardware::Time t) override { return {t, {}, {}, false}; }
  hardware::BaseLimits limits() const override { return {}; }
  /// The command the base held at time `s`.
  geometry::Twist2D at(double s) {
    std::lock_guard lock(mutex_);
    geometry::Twist2D last;
    for (const auto& [t, c] : log_)
      if (t <= s) last = c;
    return last;
  }

 private:
  std::mutex mutex_;
  std::vector<std::pair<double, geometry::Twist2D>> log_;
};

/// Claims the motors with (v, omega) from `from` seconds on; NaN after `nanAfter`.
class Forward final : public navigation::Behaviour {
 public:
  std::string name() const override { return "homing"; }
  navigation::BehaviourOutput step(const navigation::BehaviourInput& in) override {
    navigation::BehaviourOutput o;
    o.active = true;
    o.twist = {in.time > nanAfter ? std::numeric_limits<double>::quiet_NaN() : 0.2, 0.3};
    o.reason = "towards the reference view";
    return o;
  }
  double nanAfter = 1e9;
};

}  // namespace

class TestBehaviourTask : public QObject {
  Q_OBJECT
 private slots:
  void winnerDrivesTheBase() {
    auto base = std::make_shared<LastCommandBase>();
    engine::DeviceSet d;
    d.base = base;
    engine::EngineConfig cfg;
    cfg.stopAfter = hardware::fromSeconds(3.0);
    engine::Engine eng(cfg, std::make_shared<hardware::SimulatedClock>(), d);
    auto layer = std::make_shared<Forward>();
    auto task = std::make_shared<app::BehaviourTask>(
        eng,
        std::make_shared<navigation::SubsumptionArbiter>(
            std::vector<std::shared_ptr<navigation::Behaviour>>{layer}),
        "mission");
    eng.addTask("navigation", 100ms, [task](const engine::CycleContext& c) { (*task)(c); });
    std::shared_ptr<const engine::Telemetry> at1;
    eng.addTask("observer", 0ns, [&](const engine::CycleContext& c) {
      if (c.cycle == 30) at1 = eng.telemetry();
      if (c.cycle == 45) task->setEnabled(false);
    });
    eng.start();
    eng.waitUntilStopped();
    QCOMPARE(base->at(0.9).v, 0.2);
    QCOMPARE(base->at(0.9).omega, 0.3);
    QVERIFY(at1 && at1->autonomyActive);
    QCOMPARE(QString::fromStdString(at1->autonomySource), QString("mission: homing"));
    const auto decision = at1->products.get<app::NavigationDecision>(app::kNavigationProduct);
    QVERIFY(decision);
    QCOMPARE(decision->decision.winner, 0);
    QCOMPARE(QString::fromStdString(decision->decision.describe()),
             QString("homing: towards the reference view"));
    // Disabled at 1.5 s: the last command lapses after the dead-man (250 ms).
    QCOMPARE(base->at(2.5).v, 0.0);
    QVERIFY(!eng.telemetry()->autonomyActive);
  }

  void nonFiniteOutputLatchesSafeStop() {
    auto base = std::make_shared<LastCommandBase>();
    engine::DeviceSet d;
    d.base = base;
    engine::EngineConfig cfg;
    cfg.stopAfter = hardware::fromSeconds(2.0);
    engine::Engine eng(cfg, std::make_shared<hardware::SimulatedClock>(), d);
    auto layer = std::make_shared<Forward>();
    layer->nanAfter = 1.0;
    auto task = std::make_shared<app::BehaviourTask>(
        eng, std::make_shared<navigation::SubsumptionArbiter>(
                 std::vector<std::shared_ptr<navigation::Behaviour>>{layer}));
    eng.addTask("navigation", 100ms, [task](const engine::CycleContext& c) { (*task)(c); });
    eng.start();
    eng.waitUntilStopped();
    QCOMPARE(base->at(0.9).v, 0.2);
    QCOMPARE(base->at(1.2).v, 0.0);
    QCOMPARE(base->at(1.9).v, 0.0);
    const auto t = eng.telemetry();
    QVERIFY(t->safeStop);
    QCOMPARE(QString::fromStdString(t->stopReason),
             QString("safe stop: navigation: homing: non-finite command, stopping"));
  }
};

QTEST_GUILESS_MAIN(TestBehaviourTask)
#include "test_behaviour_task.moc"
