// The rendered globe of global servoing (bench/viewgraph_rendered.h): sim-osg's sphere with the
// Blue Marble map, ORB features, and the epipolar verification of descriptor matches that real
// images need. Negative control: the ratio test alone lets the start above 80 N share matches
// with a view above 60 S, on the other side of the globe. The local controller of every run
// converges on the goal view (Antarctica's ice) with the pair-distance depth and servoing without
// the tilts where they are unobservable; the mean scale and holding still are the controls.
#include <QtTest>
#include <filesystem>
#include <numbers>
#include <optional>

#include "viewgraph_rendered.h"
#include "visnav/servo/moments_controller.h"
#include "visnav/sim/free_flying_camera.h"
#include "visnav_build_paths.h"

using namespace visnav;

namespace {

struct GoalRun {
  int convergedAt = -1;
  double mm = 0.0, deg = 0.0;  // oracle, at the end
};

/// Local servoing on the goal view (Antarctica's ice) from `start`, at most `iterations`.
GoalRun servoToGoal(const bench::ViewGraphScenario& s, const servo::MomentsControllerSettings& cs,
                    const Eigen::Isometry3d& start, int iterations) {
  const auto& goal = s.views[std::size_t(s.goal)];
  const auto camera = bench::viewCamera(s, 1);
  const auto body = bench::carrierAt(s, start);
  servo::MomentsController controller(s.camera, cs);
  GoalRun r;
  for (int i = 0; i < iterations; ++i) {
    const auto current = camera.view(body->pose());
    const auto out =
        controller.compute(current.features, goal.image.features, s.matcher(current, goal.image));
    if (out.state == servo::ServoState::Converged) {
      r.convergedAt = i;
      break;
    }
    body->apply(out.twist, 0.04);
  }
  const auto e = sim::taskSpaceError(*goal.pose, body->pose());
  r.mm = 1000.0 * e.translationNorm();
  r.deg = e.angle() * 180.0 / std::numbers::pi;
  return r;
}

}  // namespace

class TestGlobeRendered : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {  // 199 rendered views, once for every test
    scenario_ = bench::renderedGlobeScenario(
        std::filesystem::path(visnav::build_paths::sourceDir()) / "resources" / "textures");
  }

  void verifiedMatchesKeepNeighboursAndRefuseTheFarSide() {
    const auto& s = *scenario_;
    QCOMPARE(int(s.views.size()), 199);
    QVERIFY(s.scene.features.empty());  // nothing of the projected features is left
    const auto start = bench::viewCamera(s, 1).view(s.start);
    QVERIFY2(start.features.size() >= 300, qPrintable(QString::number(start.features.size())));
    const int near = bench::viewNamed(s, "75/-180"), far = bench::viewNamed(s, "-60/0");
    QVERIFY(near >= 0 && far >= 0);
    const auto plain = viewgraph::descriptorMatcher();
    const std::size_t nearVerified = s.matcher(start, s.views[std::size_t(near)].image).size();
    const std::size_t farPlain = plain(start, s.views[std::size_t(far)].image).size();
    const std::size_t farVerified = s.matcher(start, s.views[std::size_t(far)].image).size();
    qInfo("start vs 75/-180: %zu verified; vs -60/0: %zu by the ratio test, %zu verified",
          nearVerified, farPlain, farVerified);
    QVERIFY(nearVerified >= 100);
    QVERIFY(farPlain >= 5);  // the control: enough for a "matchable" view
    QCOMPARE(farVerified, std::size_t(0));
    // Every land view carries features; the goal (Antarctica's ice) the fewest.
    QVERIFY(s.views[std::size_t(bench::viewNamed(s, "30/100"))].image.features.size() >= 300);
  }

  // The last metres of every strategy: the goal view from 10 mm off on each axis and 2 deg of
  // roll, and from 5 deg of roll alone. The scenario's depth moment, the mean pair distance,
  // converges to the goal; the mean scale of ORB's pyramid levels (the negative control) jumps
  // between levels and stalls more than 5 mm off, even from a start with no offset at all.
  void goalViewConvergesWithThePairDistanceDepth() {
    const auto& s = *scenario_;
    QVERIFY(s.controller.moments.depth == servo::DepthMoment::MeanDistance);
    auto meanScale = s.controller;
    meanScale.moments.depth = servo::DepthMoment::MeanScale;
    Eigen::Isometry3d offset = *s.views[std::size_t(s.goal)].pose, rolled = offset;
    offset.translate(Eigen::Vector3d(0.01, 0.01, 0.01));
    offset.rotate(Eigen::AngleAxisd(2.0 * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()));
    rolled.rotate(Eigen::AngleAxisd(5.0 * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()));
    for (const auto& start : {offset, rolled}) {
      const auto pair = servoToGoal(s, s.controller, start, 300);
      const auto scale = servoToGoal(s, meanScale, start, 300);
      qInfo("pair distance: converged at %d, %.2f mm %.3f deg; mean scale: %d, %.2f mm %.3f deg",
            pair.convergedAt, pair.mm, pair.deg, scale.convergedAt, scale.mm, scale.deg);
      QVERIFY(pair.convergedAt >= 0 && pair.convergedAt <= 100);
      QVERIFY(pair.mm <= 1.0 && pair.deg <= 0.2);
      QVERIFY(scale.mm > 5.0);
    }
  }

  // The last step of ORVS's route: from the reference view above 75 S 140 E to the pole. The two
  // views share a strip of the ice on which the tilt moments are unobservable. Servoing the other
  // four DOFs widens the strip until they are observable, and the loop converges; holding still
  // instead (the negative control) stays where it started, one grid step away.
  void lastStepToThePoleServoesWithoutTheTilts() {
    const auto& s = *scenario_;
    QVERIFY(s.controller.moments.servoWithoutTilt);
    auto hold = s.controller;
    hold.moments.servoWithoutTilt = false;
    const auto start = *s.views[std::size_t(bench::viewNamed(s, "-75/140"))].pose;
    const auto strip = servoToGoal(s, s.controller, start, 300);
    const auto held = servoToGoal(s, hold, start, 100);
    qInfo("without the tilts: converged at %d, %.2f mm %.3f deg; holding still: %.1f mm %.2f deg",
          strip.convergedAt, strip.mm, strip.deg, held.mm, held.deg);
    QVERIFY(strip.convergedAt >= 0 && strip.convergedAt <= 150);
    QVERIFY(strip.mm <= 1.0 && strip.deg <= 0.2);
    QVERIFY(held.convergedAt < 0 && held.mm > 100.0);
  }

 private:
  std::optional<bench::ViewGraphScenario> scenario_;
};

QTEST_APPLESS_MAIN(TestGlobeRendered)
#include "test_globe_rendered.moc"
