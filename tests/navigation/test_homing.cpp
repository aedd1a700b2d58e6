// Visual homing on the projected-feature simulator (thesis sec. 4.4, fig. 4.9): from 50 cm
// lateral and 3 m longitudinal offset to a residual <= 5 cm on both axes with controllers (b)
// and (c); negative controls without the virtual camera plane (raw image points while the
// pan-tilt moves) and without the regularisation of table 4.2. Ground truth only here.

#include <QtTest>
#include <cmath>
#include <limits>

#include "homing_episode.h"
#include "visnav/navigation/homing_errors.h"
#include "visnav/navigation/homing_moments_controller.h"
#include "visnav/navigation/visual_homing.h"
#include "visnav/vision/perception_pipeline.h"

using namespace visnav;
using namespace visnav::navigation;
using visnav::bench::HomingEpisodeResult;
using visnav::bench::HomingEpisodeSpec;
using visnav::bench::runHomingEpisode;

Q_DECLARE_METATYPE(visnav::navigation::HomingController)

namespace {

QString describe(const HomingEpisodeResult& r) {
  return QString("done %1 after %2 s, lateral %3 m, longitudinal %4 m, heading %5 deg: %6")
      .arg(r.done)
      .arg(r.time)
      .arg(r.lateralError)
      .arg(r.longitudinalError)
      .arg(r.headingErrorDeg)
      .arg(QString::fromStdString(r.reason));
}

/// Empty when the run arrived within the bar (Done, finite commands, <= 5 cm on both
/// axes, <= 2 deg), else what happened.
QString missedTheBar(const HomingEpisodeResult& r) {
  const bool ok = r.done && r.finite && r.lateralError <= 0.05 && r.longitudinalError <= 0.05 &&
                  r.headingErrorDeg <= 2.0;
  return ok ? QString() : describe(r);
}

/// Sign changes of omega between turns faster than 0.05 rad/s in the last steps of a run
/// (noise-level chatter of a few mrad/s near the goal does not count).
int omegaFlips(const HomingEpisodeResult& r) {
  int flips = 0;
  for (std::size_t i = 1; i < r.omegaTail.size(); ++i)
    if (r.omegaTail[i] * r.omegaTail[i - 1] < 0 && std::abs(r.omegaTail[i]) > 0.05 &&
        std::abs(r.omegaTail[i - 1]) > 0.05)
      ++flips;
  return flips;
}

}  // namespace

class TestHoming : public QObject {
  Q_OBJECT
 private slots:
  void homingFromOffset_data();
  void homingFromOffset();
  void corridorHeadingFromTheEssentialMatrix();
  void lateFeaturesWithTheirOwnJoints_data();
  void lateFeaturesWithTheirOwnJoints();
  void polarHomesOnACorridorView();
  void withoutVirtualPlaneMissesTheGoal_data();
  void withoutVirtualPlaneMissesTheGoal();
  void regularisationKeepsTheGoalFinite();
  void literalBehavioursOscillate();
  void jacobianBehindTheInterface();
  void holdsBelowMinimumFeatures();
};

void TestHoming::homingFromOffset_data() {
  QTest::addColumn<HomingController>("controller");
  QTest::addColumn<double>("lateral");
  QTest::addColumn<double>("heading");
  QTest::addColumn<int>("seed");
  QTest::addColumn<bool>("ceiling");
  QTest::newRow("moments left") << HomingController::Moments << 0.5 << 0.0 << 1 << false;
  QTest::newRow("moments right, turned") << HomingController::Moments << -0.5 << 0.08 << 2 << false;
  QTest::newRow("moments, horizontal plane")
      << HomingController::Moments << 0.5 << 0.0 << 3 << true;
  QTest::newRow("polar, horizontal plane") << HomingController::Polar << -0.5 << 0.0 << 3 << true;
  QTest::newRow("polar left") << HomingController::Polar << 0.5 << 0.0 << 1 << false;
  QTest::newRow("polar right, turned") << HomingController::Polar << -0.5 << 0.08 << 2 << false;
  // (a) on natural features: 4 well-spread matched poster features as its template.
  QTest::newRow("jacobian left") << HomingController::Jacobian << 0.5 << 0.0 << 1 << false;
}

void TestHoming::homingFromOffset() {
  QFETCH(HomingController, controller);
  QFETCH(double, lateral);
  QFETCH(double, heading);
  QFETCH(int, seed);
  QFETCH(bool, ceiling);
  HomingEpisodeSpec s;
  s.ceiling = ceiling;
  s.controller = controller;
  s.seed = std::uint64_t(seed);
  s.lateral = lateral;
  s.longitudinal = -3.0;
  s.heading = heading;
  const auto r = runHomingEpisode(s);
  const QString what = describe(r);
  qInfo("%s", qPrintable(what));
  QVERIFY2(missedTheBar(r).isEmpty(), qPrintable(what));
  QCOMPARE(r.holds, 0);
  // The gaze kept the features in the image all the way (they never left it).
  QVERIFY2(r.maxCentroidOffset < 0.25, qPrintable(QString::number(r.maxCentroidOffset)));
}

// A corridor view (features on both side walls and the end wall, homing_episode.h): one
// homography explains one wall and its decomposition misreads the parallax of the others as
// rotation; the essential matrix reads the heading. Negative control: homography only.
void TestHoming::corridorHeadingFromTheEssentialMatrix() {
  geometry::CameraIntrinsics k;
  sim::ProjectedFeatureCamera camera(k, bench::corridorScene(150, 1), sim::FeatureNoise{}, 17);
  const auto ref = camera.view(bench::panTiltCameraPose({0.0, 0.0, 0.0}, 0.0, 0.0));
  HomingErrorSettings epipolar, homographyOnly;
  epipolar.focal = homographyOnly.focal = k.fx;
  homographyOnly.epipolarShare = 0.0;
  double worstEpipolar = 0.0, worstHomography = 0.0;
  const geometry::RobotPose starts[] = {
      {0.3, -3.0, -0.12}, {-0.3, -3.0, 0.12}, {0.2, -2.0, 0.05}, {-0.4, -1.5, -0.08}};
  for (const auto& pose : starts) {
    const auto cur = camera.view(bench::panTiltCameraPose(pose, 0.0, 0.0));
    std::vector<HomingPair> pairs;
    for (const auto& m : sim::matchByIdentity(cur, ref)) {
      const auto& c = cur.features.features[std::size_t(m.query)];
      const auto& r = ref.features.features[std::size_t(m.train)];
      pairs.push_back({(c.u - k.cx) / k.fx, (c.v - k.cy) / k.fy, (r.u - k.cx) / k.fx,
                       (r.v - k.cy) / k.fy, c.sigma, r.sigma, 0.0, -1});
    }
    const auto e = planarHomingErrors(pairs, VirtualPlaneKind::Vertical, epipolar);
    const auto h = planarHomingErrors(pairs, VirtualPlaneKind::Vertical, homographyOnly);
    QVERIFY2(e.valid && h.valid, qPrintable(QString::fromStdString(e.reason + h.reason)));
    QVERIFY(e.model == HomingErrorModel::Epipolar);
    const double truth = -pose.theta;  // the turn back to the goal heading, + left
    const double de = std::abs(e.heading - truth) * 180 / M_PI;
    const double dh = std::abs(h.heading - truth) * 180 / M_PI;
    qInfo(
        "start (%.1f, %.1f, %.1f deg), %zu pairs: heading error %.2f deg (essential, %d "
        "inliers), %.2f deg (homography, %d inliers)",
        pose.x, pose.z, pose.theta * 180 / M_PI, pairs.size(), de, e.inliers, dh, h.inliers);
    worstEpipolar = std::max(worstEpipolar, de);
    worstHomography = std::max(worstHomography, dh);
  }
  QVERIFY2(worstEpipolar < 0.5, qPrintable(QString::number(worstEpipolar)));
  QVERIFY2(worstHomography > 1.5 && worstHomography > 4.0 * worstEpipolar,
           qPrintable(QString::number(worstHomography)));
}

// Features as the navigation schedule delivers them: 2 Hz, from the image of the period before
// (0.5 s old), homing at 10 Hz. Mapped with the joints of their image and turned by the yaw
// since, (b) and (c) arrive; mapped with the current joints (the negative control) they steer by
// a heading half a second stale and miss.
void TestHoming::lateFeaturesWithTheirOwnJoints_data() {
  QTest::addColumn<HomingController>("controller");
  QTest::newRow("moments") << HomingController::Moments;
  QTest::newRow("polar") << HomingController::Polar;
}

void TestHoming::lateFeaturesWithTheirOwnJoints() {
  QFETCH(HomingController, controller);
  HomingEpisodeSpec s;
  s.controller = controller;
  s.lateral = 0.5;
  s.heading = 8.0 * M_PI / 180.0;
  s.featureEverySteps = 5;
  const auto r = runHomingEpisode(s);
  const QString what = describe(r);
  qInfo("with the image's joints: %s", qPrintable(what));
  QVERIFY2(missedTheBar(r).isEmpty(), qPrintable(what));

  s.compensateAge = false;
  const auto stale = runHomingEpisode(s);
  qInfo("with the current joints: %s", qPrintable(describe(stale)));
  QVERIFY2(!missedTheBar(stale).isEmpty(), qPrintable(describe(stale)));
}

// Controller (c) homes on that corridor view from 0.3 m lateral, 3 m behind, 10 deg turned: after
// the run the robot is within the 5 cm / 2 deg of the goal. Its own convergence test
// (thresholds in units of the feature distance, here 2-10 m) need not fire within the 80 s: gcc
// converges after 48 s (1.8 / 4.3 cm, 1.0 deg), clang-14 is still in the final alignment at
// rho 0.037 (3.0 / 1.1 cm, 1.9 deg); the bench's corridor entry counts arrivals.
void TestHoming::polarHomesOnACorridorView() {
  HomingEpisodeSpec s;
  s.corridor = true;
  s.controller = HomingController::Polar;
  s.lateral = 0.3;
  s.heading = 10.0 * M_PI / 180.0;
  const auto r = runHomingEpisode(s);
  const QString what = describe(r);
  qInfo("%s", qPrintable(what));
  QVERIFY2(r.finite, qPrintable(what));
  QVERIFY2(r.lateralError <= 0.05 && r.longitudinalError <= 0.05, qPrintable(what));
  QVERIFY2(r.headingErrorDeg <= 2.0, qPrintable(what));
}

void TestHoming::withoutVirtualPlaneMissesTheGoal_data() {
  QTest::addColumn<HomingController>("controller");
  QTest::newRow("moments") << HomingController::Moments;
  QTest::newRow("polar") << HomingController::Polar;
}

void TestHoming::withoutVirtualPlaneMissesTheGoal() {
  // Raw image points while the gaze turns the camera: the pan shows up as robot rotation, so
  // the image errors vanish at a pose whose heading is off by the pan. Judged over five starts:
  // most miss, but which ones is compiler-sensitive (moments from seed 1 ends 7 deg off with gcc
  // and within 0.7 deg with clang-14); with the virtual plane, homingFromOffset reaches such
  // starts.
  QFETCH(HomingController, controller);
  struct Start {
    int seed;
    double lateral;
  };
  int atGoal = 0, missed = 0;
  for (const Start st :
       {Start{1, 0.5}, Start{1, -0.5}, Start{2, 0.5}, Start{2, -0.5}, Start{3, 0.5}}) {
    HomingEpisodeSpec s;
    s.controller = controller;
    s.virtualPlane = false;
    s.seed = std::uint64_t(st.seed);
    s.lateral = st.lateral;
    const auto r = runHomingEpisode(s);
    qInfo("without the virtual plane, seed %d lateral %+.1f: %s", st.seed, st.lateral,
          qPrintable(describe(r)));
    if (r.done && r.lateralError <= 0.05 && r.longitudinalError <= 0.05 && r.headingErrorDeg <= 2.0)
      ++atGoal;
    if (r.headingErrorDeg > 5.0 || r.lateralError > 0.05) ++missed;
  }
  QVERIFY2(atGoal <= 2, qPrintable(QString("%1 of 5 starts reached the goal").arg(atGoal)));
  QVERIFY2(missed >= 3, qPrintable(QString("only %1 of 5 starts missed").arg(missed)));
}

void TestHoming::regularisationKeepsTheGoalFinite() {
  MomentsHomingSettings reg, lit;
  lit.regularised = false;
  PlanarHomingErrors e;
  e.valid = true;
  // Exactly at the goal.
  const auto atGoal = momentsBehaviours(e, reg);
  for (double x : {atGoal.v1, atGoal.w2, atGoal.v3, atGoal.w4}) QCOMPARE(x, 0.0);
  const auto litGoal = momentsBehaviours(e, lit);
  QVERIFY(!std::isfinite(litGoal.v1) || !std::isfinite(litGoal.w2) || !std::isfinite(litGoal.v3) ||
          !std::isfinite(litGoal.w4));
  // Around the goal: every behaviour finite and bounded by its gain times its error.
  int literalHuge = 0;
  for (double a : {1e-12, 1e-8, 1e-5, 1e-3, 1e-2})
    for (double b : {0.0, 1e-9, 1e-4, 1e-2}) {
      e.lateral = a;
      e.longitudinal = -b;
      e.heading = b - a;
      const auto r = momentsBehaviours(e, reg);
      for (double x : {r.v1, r.w2, r.v3, r.w4}) QVERIFY(std::isfinite(x));
      QVERIFY(std::abs(r.v1) <= reg.k1 * b + 1e-15);
      QVERIFY(std::abs(r.w2) <= reg.k2 * std::abs(e.heading) + 1e-15);
      QVERIFY(std::abs(r.w4) <= reg.k4 * a + 1e-15);
      const auto l = momentsBehaviours(e, lit);
      for (double x : {l.v1, l.w2, l.v3, l.w4})
        if (!std::isfinite(x) || std::abs(x) > 10.0) ++literalHuge;
    }
  QVERIFY2(literalHuge > 5, qPrintable(QString::number(literalHuge)));
}

void TestHoming::literalBehavioursOscillate() {
  HomingEpisodeSpec s;
  s.controller = HomingController::Moments;
  const auto good = runHomingEpisode(s);
  s.moments.regularised = false;
  const auto bad = runHomingEpisode(s);
  QVERIFY2(good.done && omegaFlips(good) < 10, qPrintable(describe(good)));
  QVERIFY2(!bad.done, qPrintable(describe(bad)));
  QVERIFY2(omegaFlips(bad) >= 10, qPrintable(QString::number(omegaFlips(bad))));
}

void TestHoming::jacobianBehindTheInterface() {
  // makeHomingControl(Jacobian) gives controller (a) on natural features; it refuses the
  // horizontal plane (its Jacobian is for the vertical one) and too few features.
  auto c = makeHomingControl(HomingController::Jacobian);
  QVERIFY(c);
  QCOMPARE(c->kind(), HomingController::Jacobian);
  QCOMPARE(c->minimumFeatures(), 4);
  HomingStepInput in;
  for (int i = 0; i < 6; ++i) {
    HomingPair p;
    p.xRef = -0.3 + 0.12 * i;
    p.yRef = i % 2 ? -0.2 : 0.15;
    p.xCur = 0.9 * p.xRef + 0.02;
    p.yCur = 0.9 * p.yRef;
    in.pairs.push_back(p);
  }
  const auto ok = c->step(in);
  QVERIFY2(ok.valid, ok.reason.c_str());
  QVERIFY(ok.twist.v > 0);  // the features are smaller than in the reference: drive forward
  in.plane = VirtualPlaneKind::Horizontal;
  const auto up = c->step(in);
  QVERIFY(!up.valid && up.twist.v == 0.0 && up.twist.omega == 0.0);
  QVERIFY2(QString::fromStdString(up.reason).contains("vertical virtual plane only"),
           up.reason.c_str());
  in.plane = VirtualPlaneKind::Vertical;
  in.pairs.resize(3);
  c->reset();
  const auto few = c->step(in);
  QVERIFY(!few.valid && few.twist.v == 0.0);
}

void TestHoming::holdsBelowMinimumFeatures() {
  VisualHomingSettings hs;
  VisualHoming homing(makeHomingControl(HomingController::Polar), hs);
  BehaviourInput in;
  QVERIFY(!homing.step(in).active);  // no reference view: passive
  auto ref = std::make_shared<vision::FeatureSet>();
  for (int i = 0; i < 6; ++i) {
    vision::AugmentedFeature f;
    f.u = float(200 + 40 * i);
    f.v = float(200 + 15 * (i % 3));
    f.sigma = 3.f;
    ref->features.push_back(f);
  }
  homing.setReferences({HomingReference{ref, 0.0, 0.0, nullptr, "goal"}});
  auto fp = std::make_shared<vision::FeatureProducts>();
  fp->features = *ref;
  fp->reference = ref;
  for (int i = 0; i < 3; ++i) fp->matches.push_back({i, i, 1.f, 2.f});
  auto frame = std::make_shared<vision::PerceptionFrame>();
  frame->features = fp;
  in.perception = frame;
  const auto out = homing.step(in);
  QVERIFY(out.active);
  QCOMPARE(out.twist.v, 0.0);
  QCOMPARE(out.twist.omega, 0.0);
  QVERIFY2(QString::fromStdString(out.reason).contains("too few matched features: 3 < 4"),
           out.reason.c_str());
  QVERIFY(out.progress == BehaviourProgress::Running);
  // Matches against some other reference view: holds too, saying so.
  auto other = std::make_shared<vision::FeatureProducts>(*fp);
  other->reference = std::make_shared<vision::FeatureSet>(*ref);
  for (int i = 3; i < 6; ++i) other->matches.push_back({i, i, 1.f, 2.f});
  auto frame2 = std::make_shared<vision::PerceptionFrame>();
  frame2->features = other;
  in.perception = frame2;
  const auto out2 = homing.step(in);
  QVERIFY(out2.active);
  QCOMPARE(out2.twist.v, 0.0);
  QVERIFY2(QString::fromStdString(out2.reason).contains("not against reference view 0"),
           out2.reason.c_str());
}

QTEST_GUILESS_MAIN(TestHoming)
#include "test_homing.moc"
