// Fault injection: the matched features fall below the controller's minimum in the middle of a
// servo run, and in the middle of a visual homing run (sec. 4.4; the projected-feature homing
// episode of bench/homing_episode.h) (issue 10: "feature loss below the controller minimum during
// servoing → hold still, report, resume when features return; never a non-finite command").
// Projected-feature camera, seeded; the oracle reads the pose. Moments (6 DOF, minimum 3) and the
// virtual camera plane (minimum 4). Control: without the loss the same window is never held still,
// so the assertion that the robot held still during the window is caused by the loss.

#include <QtTest>
#include <cmath>
#include <memory>

#include "../servo/servo_fixtures.h"
#include "homing_episode.h"
#include "visnav/servo/moments_controller.h"
#include "visnav/servo/virtual_plane_controller.h"
#include "visnav/sim/servo_episode.h"

using namespace visnav;
using namespace visnav::testing;

namespace {

constexpr int kLossFrom = 15, kLossUntil = 60;

struct LossRun {
  sim::ServoEpisodeResult result;
  int heldInWindow = 0, windowIterations = 0, nonFinite = 0;
  double poseDriftMm = 0.0;  ///< oracle: translation moved during the window
  std::string reason;
};

LossRun run(const char* controller, int keep, bool lose) {
  const auto k = servoCamera();
  const auto wMcd = desiredCamera(0.5);
  const auto start =
      sim::displacedCamera(wMcd, {0.03, -0.02, -0.05}, rotXYZ(4 * kDeg, -3 * kDeg, 20 * kDeg));
  sim::ProjectedFeatureCamera cam(k, poster(), sim::FeatureNoise{0.3, 0.5, 0.01}, 12);
  std::unique_ptr<servo::VisualServoController> c;
  if (std::string(controller) == "moments")
    c = std::make_unique<servo::MomentsController>(k);
  else
    c = std::make_unique<servo::VirtualPlaneController>(k);
  sim::ServoEpisodeSettings es;
  es.maxIterations = 600;
  if (lose)
    es.loseMatches = [keep](int i, std::vector<vision::FeatureMatch>& m) {
      if (i >= kLossFrom && i<kLossUntil&& int(m.size())> keep) m.resize(std::size_t(keep));
    };
  LossRun r;
  r.result = sim::runServoEpisode(cam, *c, wMcd, start, es);
  const auto& tr = r.result.trace;
  for (const auto& it : tr) {
    if (!it.twist.v.allFinite() || !it.twist.w.allFinite()) ++r.nonFinite;
    if (it.iteration >= kLossFrom && it.iteration < kLossUntil) {
      ++r.windowIterations;
      if (it.state == servo::ServoState::HoldingStill && it.twist.isZero()) {
        ++r.heldInWindow;
        if (r.reason.empty()) r.reason = it.reason;
      }
    }
  }
  if (int(tr.size()) > kLossUntil)
    r.poseDriftMm =
        1e3 * (tr[kLossUntil].task.translation - tr[kLossFrom + 1].task.translation).norm();
  return r;
}

constexpr int kHomingLossFrom = 40, kHomingLossUntil = 90;  // steps of 0.1 s

struct HomingLossRun {
  bench::HomingEpisodeResult result;
  int held = 0, window = 0, nonFinite = 0;
  double driftMm = 0.0;           ///< ground truth: moved from 1.5 s into the loss to its end
  double firstStepDriftMm = 0.0;  ///< ground truth: moved over the whole window (deceleration)
  std::string reason;
};

HomingLossRun homingRun(navigation::HomingController controller, int keep, bool lose) {
  bench::HomingEpisodeSpec s;
  s.controller = controller;
  s.seed = 1;
  s.lateral = 0.5;
  s.longitudinal = -3.0;
  if (lose)
    s.loseMatches = [keep](int i, std::vector<vision::FeatureMatch>& m) {
      if (i >= kHomingLossFrom && i<kHomingLossUntil&& int(m.size())> keep)
        m.resize(std::size_t(keep));
    };
  HomingLossRun r;
  r.result = bench::runHomingEpisode(s);
  const auto& st = r.result.steps;
  for (const auto& x : st) {
    if (!std::isfinite(x.twist.v) || !std::isfinite(x.twist.omega)) ++r.nonFinite;
    if (x.step < kHomingLossFrom || x.step >= kHomingLossUntil) continue;
    ++r.window;
    if (x.twist.v == 0.0 && x.twist.omega == 0.0) {
      ++r.held;
      if (r.reason.empty()) r.reason = x.reason;
    }
  }
  if (int(st.size()) > kHomingLossUntil) {
    r.driftMm = 1e3 * geometry::distance(st[kHomingLossFrom + 15].pose, st[kHomingLossUntil].pose);
    r.firstStepDriftMm =
        1e3 * geometry::distance(st[kHomingLossFrom].pose, st[kHomingLossUntil].pose);
  }
  return r;
}

}  // namespace

class TestFeatureLoss : public QObject {
  Q_OBJECT

 private slots:
  void holdsStillReportsAndResumes_data() {
    QTest::addColumn<QString>("controller");
    QTest::addColumn<int>("keep");  // matches left during the loss: one below the minimum
    QTest::newRow("moments, 2 of ~250 matches") << "moments" << 2;
    QTest::newRow("virtual plane, 3 of ~250 matches") << "virtual-plane" << 3;
  }

  void holdsStillReportsAndResumes() {
    QFETCH(QString, controller);
    QFETCH(int, keep);
    const auto name = controller.toStdString();
    const LossRun lost = run(name.c_str(), keep, true);
    const LossRun control = run(name.c_str(), keep, false);
    qInfo(
        "%s: loss in iterations %d-%d: held still %d of %d (reason '%s'), drift %.4f mm, "
        "non-finite %d; converged %d at %d, residual %.3f mm %.3f deg; without the loss held %d "
        "of %d, converged at %d",
        name.c_str(), kLossFrom, kLossUntil - 1, lost.heldInWindow, lost.windowIterations,
        lost.reason.c_str(), lost.poseDriftMm, lost.nonFinite, int(lost.result.converged),
        lost.result.iterations, lost.result.residualMm, lost.result.residualDeg,
        control.heldInWindow, control.windowIterations, control.result.iterations);
    QCOMPARE(lost.windowIterations, kLossUntil - kLossFrom);
    QCOMPARE(lost.heldInWindow, lost.windowIterations);  // every iteration of the loss
    QVERIFY2(!lost.reason.empty(), "holding still must say why");
    QVERIFY(lost.poseDriftMm < 1e-9);  // nothing moved while held
    QCOMPARE(lost.nonFinite, 0);
    QVERIFY2(lost.result.converged, lost.result.failure.c_str());  // resumed when they returned
    QVERIFY(lost.result.residualMm < 1.0 && lost.result.residualDeg < 0.2);
    QVERIFY(lost.result.iterations > kLossUntil);
    // control: the same run without the loss drives through the window
    QCOMPARE(control.heldInWindow, 0);
    QCOMPARE(control.nonFinite, 0);
  }

  void homingHoldsStillReportsAndResumes_data() {
    QTest::addColumn<int>("controller");
    QTest::newRow("moments (b), 3 matches, minimum 4")
        << int(navigation::HomingController::Moments);
    QTest::newRow("polar (c), 3 matches, minimum 4") << int(navigation::HomingController::Polar);
  }

  void homingHoldsStillReportsAndResumes() {
    QFETCH(int, controller);
    const auto c = navigation::HomingController(controller);
    const HomingLossRun lost = homingRun(c, 3, true);
    const HomingLossRun control = homingRun(c, 3, false);
    const auto& res = lost.result;
    qInfo(
        "homing %s: loss in steps %d-%d: held still %d of %d (reason '%s'), moved %.2f mm while "
        "decelerating, %.4f mm after 1.5 s, non-finite %d; done %d after %.1f s, lateral %.3f m, "
        "longitudinal %.3f m, heading %.2f deg; without the loss held %d of %d, done after %.1f s",
        std::string(navigation::homingControllerName(c)).c_str(), kHomingLossFrom,
        kHomingLossUntil - 1, lost.held, lost.window, lost.reason.c_str(), lost.firstStepDriftMm,
        lost.driftMm, lost.nonFinite, int(res.done), res.time, res.lateralError,
        res.longitudinalError, res.headingErrorDeg, control.held, control.window,
        control.result.time);
    QCOMPARE(lost.window, kHomingLossUntil - kHomingLossFrom);  // still homing in the window
    QCOMPARE(lost.held, lost.window);                           // a zero command in every step
    QVERIFY2(QString::fromStdString(lost.reason).contains("too few matched features: 3 < 4"),
             lost.reason.c_str());
    QVERIFY2(lost.driftMm < 0.01, qPrintable(QString::number(lost.driftMm)));  // stood still
    QCOMPARE(lost.nonFinite, 0);
    // Resumed when the features returned, to the goal.
    QVERIFY2(res.done, res.reason.c_str());
    QVERIFY(res.time > kHomingLossUntil * 0.1);
    QVERIFY(res.lateralError <= 0.05 && res.longitudinalError <= 0.05);
    QVERIFY(res.headingErrorDeg <= 2.0);
    // Control: the same run without the loss drives through the window.
    QCOMPARE(control.held, 0);
    QVERIFY(control.firstStepDriftMm > 50.0);
    QCOMPARE(control.nonFinite, 0);
  }
};

QTEST_GUILESS_MAIN(TestFeatureLoss)
#include "test_feature_loss.moc"
