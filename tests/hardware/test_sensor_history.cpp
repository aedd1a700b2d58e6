// SensorHistory: odometry and pan-tilt interpolated to a camera frame's own stamp (issue 9 item
// 3). Unit cases (interpolation, heading across +-pi, hold limit, too old), and the engine with a
// camera whose images are 120 ms old while the base turns at a constant rate: the history gives
// the yaw at the image time; the cycle's odometry (the negative control) is off by omega x 120 ms.

#include <QtTest>
#include <cmath>
#include <numbers>

#include "visnav/engine/engine.h"
#include "visnav/hardware/sensor_history.h"

using namespace visnav;
using namespace visnav::hardware;
using namespace std::chrono_literals;

namespace {

constexpr double kOmega = 0.8;  ///< rad/s of the turning base

Odometry odo(double t, double x, double theta) {
  Odometry o;
  o.stamp = fromSeconds(t);
  o.pose = {x, 0.0, theta};
  return o;
}

/// Turns on the spot at kOmega; odometry is exact (theta = omega t).
class TurningBase final : public MobileBase {
 public:
  std::string name() const override { return "base"; }
  void setTwist(const geometry::Twist2D&, Time) override {}
  Odometry readOdometry(Time t) override {
    return odo(toSeconds(t), 0.0, geometry::wrapAngle(kOmega * toSeconds(t)));
  }
  BaseLimits limits() const override { return {}; }
};

/// Delivers at time t the image acquired at t - latency.
class LateCamera final : public Camera {
 public:
  std::string name() const override { return "omni"; }
  CameraKind kind() const override { return CameraKind::Omnidirectional; }
  geometry::CameraIntrinsics intrinsics() const override { return {}; }
  geometry::ParabolicOmniModel omniModel() const override { return {}; }
  Frame grab(Time t) override { return {cv::Mat(4, 4, CV_8UC3, cv::Scalar(0)), t - 120ms, ++n_}; }

 private:
  std::uint64_t n_ = 0;
};

}  // namespace

class TestSensorHistory : public QObject {
  Q_OBJECT
 private slots:
  void interpolatesBetweenSamples() {
    SensorHistory h;
    h.add(odo(1.0, 0.0, 0.0));
    h.add(odo(1.1, 1.0, 0.2));
    const auto mid = h.odometryAt(fromSeconds(1.075));
    QVERIFY(mid);
    QVERIFY(std::abs(mid->pose.x - 0.75) < 1e-9);
    QVERIFY(std::abs(mid->pose.theta - 0.15) < 1e-9);
    QCOMPARE(mid->stamp, fromSeconds(1.075));
    QVERIFY(!h.odometryAt(fromSeconds(0.9)));   // older than anything kept
    QVERIFY(h.odometryAt(fromSeconds(1.15)));   // held within 100 ms
    QVERIFY(!h.odometryAt(fromSeconds(1.25)));  // stale: no answer
    h.add(odo(1.05, 9.0, 9.0));                 // not newer: ignored
    QVERIFY(std::abs(h.odometryAt(fromSeconds(1.05))->pose.x - 0.5) < 1e-9);
  }

  void headingTakesTheShorterArc() {
    SensorHistory h;
    h.add(odo(0.0, 0.0, std::numbers::pi - 0.1));
    h.add(odo(1.0, 0.0, -std::numbers::pi + 0.1));  // crossed +-pi going left
    const auto mid = h.odometryAt(fromSeconds(0.5));
    QVERIFY(std::abs(std::abs(mid->pose.theta) - std::numbers::pi) < 1e-9);  // not 0
  }

  void panTiltAndSpan() {
    SensorHistory h(500ms);
    for (int i = 0; i <= 20; ++i) h.add(PanTiltState{fromSeconds(0.1 * i), 0.1 * i, -0.05 * i});
    const auto p = h.panTiltAt(fromSeconds(1.85));
    QVERIFY(p && std::abs(p->pan - 1.85) < 1e-9 && std::abs(p->tilt + 0.925) < 1e-9);
    QVERIFY(!h.panTiltAt(fromSeconds(1.0)));  // dropped: older than the span
  }

  void engineGivesTheStateAtTheImageTime() {
    engine::DeviceSet d;
    d.base = std::make_shared<TurningBase>();
    d.cameras.push_back(std::make_shared<LateCamera>());
    engine::EngineConfig cfg;
    cfg.stopAfter = fromSeconds(2.0);
    engine::Engine eng(cfg, std::make_shared<SimulatedClock>(), d);
    double worstHistory = 0, worstCycle = 0;
    int checked = 0;
    eng.addTask("check", 0ns, [&](const engine::CycleContext& c) {
      if (c.frames.empty() || toSeconds(c.now) < 0.5) return;
      QVERIFY(c.history);
      const auto& f = c.frames.front().frame;
      const double truth = kOmega * toSeconds(f.stamp);
      const auto at = c.history->odometryAt(f.stamp);
      QVERIFY(at);
      worstHistory = std::max(worstHistory, std::abs(geometry::wrapAngle(at->pose.theta - truth)));
      worstCycle =
          std::max(worstCycle, std::abs(geometry::wrapAngle(c.odometry.pose.theta - truth)));
      ++checked;
    });
    eng.start();
    eng.waitUntilStopped();
    QVERIFY(checked > 30);
    QVERIFY2(worstHistory < 1e-6, qPrintable(QString::number(worstHistory)));
    QVERIFY2(worstCycle > 0.9 * kOmega * 0.12, qPrintable(QString::number(worstCycle)));
  }
};

QTEST_GUILESS_MAIN(TestSensorHistory)
#include "test_sensor_history.moc"
