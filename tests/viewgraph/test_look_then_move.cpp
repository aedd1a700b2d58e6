// Look-then-move pose estimation on the projected-feature box (sec. 6.5, issue 8 item 6): the
// image rotation that tells opposite azimuths apart near the pole, a reduced experiment (four test
// views per radius) with its negative controls, SII's fallback to FSI, two look-then-move runs
// against servoing directly, and the bench's JSON and checks. The estimator's parts without a
// scene are test_view_interpolation.
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "look_then_move.h"
#include "visnav/sim/view_hemisphere.h"
#include "visnav/viewgraph/image_rotation.h"

using namespace visnav;
using namespace visnav::viewgraph;

class TestLookThenMove : public QObject {
  Q_OBJECT
  std::optional<bench::PoseScene> scene_;
  std::optional<PoseEstimator> estimator_;
  std::map<std::string, bench::PoseErrors> errors_;

 private slots:
  void initTestCase() {
    scene_ = bench::poseScene();
    estimator_.emplace(scene_->references, scene_->matcher);
  }

  void imageRotationTellsOppositeAzimuthsApart() {
    // The features' orientations measure the image's rotation between two views; the cameras'
    // rotations predict it. On the projected box, for pairs of views 10-25 deg apart around
    // the pole, the two agree to a few degrees. A view at azimuth 140, elevation 75 and the
    // estimate the interior angles of the box's top give (it looks the same turned by half a
    // turn, from azimuth -40 over the pole) are told apart by the rotation to the reference at
    // azimuth -60: the control is that the wrong estimate's prediction is off by far more.
    sim::ProjectedFeatureCamera camera(scene_->camera, scene_->scene, scene_->noise, 31);
    const auto view = [&](double az, double el) {
      const sim::HemispherePose p{az, el, 0.235};
      return std::pair{bench::poseImage(*scene_, camera, sim::hemisphereCamera(p)),
                       Eigen::Matrix3d(sim::hemisphereCamera(p).linear())};
    };
    const auto rotationOf = [&](const auto& current, const auto& reference) {
      return measuredRotation(current.first, reference.first,
                              scene_->matcher(current.first, reference.first));
    };
    double worst = 0.0;
    for (const auto& [a, b] : std::vector<std::pair<std::array<double, 2>, std::array<double, 2>>>{
             {{140, 75}, {120, 80.6}},
             {{140, 75}, {180, 80.6}},
             {{-20, 77}, {0, 90}},
             {{30, 40}, {40, 50}},
             {{-100, 60}, {-120, 71.2}}}) {
      const auto current = view(a[0], a[1]), reference = view(b[0], b[1]);
      const auto r = rotationOf(current, reference);
      QVERIFY(r.matches >= 20 && r.coherence > 0.9);
      worst = std::max(worst, std::abs(azimuthDifferenceDeg(
                                  r.deg, predictedRotationDeg(current.second, reference.second))));
    }
    const auto current = view(140, 75), reference = view(-60, 80.6);
    const auto r = rotationOf(current, reference);
    const Eigen::Matrix3d wrong = sim::hemisphereCamera({-50, 87, 0.235}).linear();
    const double right = std::abs(
        azimuthDifferenceDeg(r.deg, predictedRotationDeg(current.second, reference.second)));
    const double off =
        std::abs(azimuthDifferenceDeg(r.deg, predictedRotationDeg(wrong, reference.second)));
    // The estimator's camera at an estimate is upright, as the hemisphere's views are.
    double uprightOff = 0.0;
    for (const auto& [az, el] :
         std::vector<std::pair<double, double>>{{-50, 87}, {140, 15}, {0, 60}})
      uprightOff = std::max(uprightOff, (*uprightCameraRotation(viewDirection(az, el)) -
                                         sim::hemisphereCamera({az, el, 0.2}).linear())
                                            .norm());
    QVERIFY(!uprightCameraRotation(viewDirection(0, 90)));
    qInfo(
        "measured less predicted rotation: at most %.2f deg over 5 pairs, %.2f deg across the "
        "pole; the wrong estimate %.1f deg",
        worst, right, off);
    QVERIFY(worst < 4.0 && right < 4.0);
    QVERIFY(off > 90.0);
    QVERIFY(uprightOff < 1e-9);
  }

  void reducedExperiment() {
#ifdef VISNAV_SANITIZER_TREE
    // 48 views take about 145 s under ASan + UBSan (3 s in the release tree): a third of the
    // sanitizer stage's test time. benchJsonAndChecks runs every estimator and variant on 12
    // views in this tree; the release tree checks the bar here.
    QSKIP("48 views are the release tree's check; benchJsonAndChecks runs the same code here");
#endif
    QElapsedTimer timer;
    timer.start();
    QCOMPARE(int(scene_->references.size()), 3 * 192);
    const auto views = bench::poseTestViews(*scene_, 4, 12, 101);
    errors_ = bench::evaluatePose(*estimator_, views);
    for (const auto& [name, e] : errors_)
      qInfo(
          "%-20s az %.3f deg  el %.3f deg  r %.1f mm  great circle %.3f deg  (%d views, %d "
          "interpolated, %d corrected, %.1f ms/view)",
          name.c_str(), e.azimuthDeg, e.elevationDeg, e.radiusMm, e.greatCircleDeg, e.views,
          e.interpolated, e.corrected, e.msPerView);
    qInfo("%zu reference views, %zu test views, %.1f s", scene_->references.size(), views.size(),
          timer.elapsed() / 1000.0);
    const auto &sii = errors_.at("sii"), &snn = errors_.at("snn"), &wann = errors_.at("wann");
    const auto& fsi = errors_.at("fsi");
    QCOMPARE(sii.views, 48);
    QVERIFY(sii.interpolated >= 46);
    // Issue 8's bar (measured 0.380 deg / 0.243 deg / 0.2 mm on these views, 0.363 / 0.221 deg /
    // 0.32 mm on all 672); on 48 views the elevation is held at 0.30 deg.
    QVERIFY(sii.azimuthDeg <= 0.82);
    QVERIFY(sii.radiusMm <= 20.0);
    QVERIFY(sii.elevationDeg <= 0.30);
    // The radius from the features' scale against the angles alone (the thesis's; 0.308 deg and
    // 5.7 mm here): the angles leave the radius loose where a face is nearly fronto-parallel.
    const auto& angles = errors_.at("sii_angles_only");
    QVERIFY(sii.radiusMm < 0.25 * angles.radiusMm);
    QVERIFY(sii.elevationDeg < angles.elevationDeg - 0.03);
    // SII beats the nearest-neighbour methods and fixed-scale interpolation by a wide margin.
    QVERIFY(sii.greatCircleDeg < 0.25 * snn.greatCircleDeg);
    QVERIFY(sii.greatCircleDeg < 0.25 * wann.greatCircleDeg);
    QVERIFY(sii.greatCircleDeg < fsi.greatCircleDeg);
    QVERIFY(sii.radiusMm < 0.5 * snn.radiusMm);
    // SII's own direction where FSI's is the better determined (0.369 deg of great circle
    // against 0.361 blended; rendered, seed 1: 1.38 deg of azimuth against 1.20).
    QVERIFY(sii.greatCircleDeg < errors_.at("sii_own_direction").greatCircleDeg);
    // Negative control: without the false-neighbour correction SII stays inside the most
    // similar views' region, which often does not enclose the true view.
    const auto& plain = errors_.at("sii_no_correction");
    QVERIFY(plain.corrected == 0 && sii.corrected > 0);
    QVERIFY(plain.greatCircleDeg > 2.0 * sii.greatCircleDeg);
    QVERIFY(plain.azimuthDeg > 0.82);
  }

  void siiFallsBackToFsiWhenTheHemispheresShareNothing() {
    // Real features across a scale change: the views on the other hemispheres share nothing
    // with the current view (their labels moved away), so SII's nine views have no common
    // feature. SII then takes FSI's estimate on the most similar hemisphere; the control, the
    // thesis's SII alone, can only give WANN's.
    auto refs = scene_->references;
    for (std::size_t v = 0; v < refs.size(); ++v)
      if (std::abs(scene_->referencePoses[v].radius - 0.235) > 1e-9)
        for (auto& label : refs[v].image.labels) label += 1000000;
    const PoseEstimator estimator(refs, scene_->matcher);
    const auto views = bench::poseTestViews(*scene_, 6, 1, 202);  // all at 235 mm
    PoseEstimationSettings alone;
    alone.fixedScaleFallback = false;
    int fellBack = 0;
    double fallbackDeg = 0.0, wannDeg = 0.0;
    for (const auto& v : views) {
      const auto m = estimator.match(v.image);
      const auto e = estimator.estimate(v.image, m, PoseMethod::Sii, estimator.settings());
      const auto w = estimator.estimate(v.image, m, PoseMethod::Sii, alone);
      QVERIFY(!w.interpolated && !w.fixedScale);
      if (e.fixedScale) {
        QVERIFY(e.interpolated && e.method == PoseMethod::Sii);
        QVERIFY2(e.failure.find("scale-invariant") == 0, e.failure.c_str());
        ++fellBack;
      }
      const sim::HemispherePose est{e.viewpoint.azimuthDeg, e.viewpoint.elevationDeg, 0.235},
          wann{w.viewpoint.azimuthDeg, w.viewpoint.elevationDeg, 0.235};
      fallbackDeg += sim::hemisphereAngleDeg(est, v.truth) / double(views.size());
      wannDeg += sim::hemisphereAngleDeg(wann, v.truth) / double(views.size());
    }
    qInfo("SII on one shared hemisphere: %d of %zu by FSI, %.2f deg (WANN %.2f deg)", fellBack,
          views.size(), fallbackDeg, wannDeg);
    QCOMPARE(fellBack, int(views.size()));
    QVERIFY(fallbackDeg < 0.5 * wannDeg);
  }

  void lookThenMoveBeatsServoingFromTheStart() {
    const int goal = bench::lookThenMoveGoal(*scene_);
    QVERIFY(goal >= 0);
    const auto run = [&](const sim::HemispherePose& start) {
      const auto r = bench::runLookThenMove(*scene_, *estimator_, start, goal, 5);
      const auto& l = r.lookThenMove;
      qInfo(
          "start %.0f/%.0f/%.0f mm: SII %.2f/%.2f/%.1f mm, after the move %.1f mm %.2f deg; "
          "look-then-move %s in %d, residual %.2f mm %.3f deg; direct %s in %d, residual %.1f mm "
          "%.2f deg %s",
          start.azimuthDeg, start.elevationDeg, 1000 * start.radius, l.estimate.azimuthDeg,
          l.estimate.elevationDeg, 1000 * l.estimate.radius, l.afterMoveMm, l.afterMoveDeg,
          l.converged ? "converged" : "NOT converged", l.iterations, l.residualMm, l.residualDeg,
          r.direct.converged ? "converged" : "NOT converged", r.direct.iterations,
          r.direct.residualMm, r.direct.residualDeg, r.direct.failure.c_str());
      return r;
    };
    // Opposite the goal (about 100 deg away): the start shares no feature with the goal view.
    const auto far = run({150, 30, 0.25});
    QVERIFY(far.lookThenMove.converged);
    QVERIFY(far.lookThenMove.afterMoveMm < 30.0);
    QVERIFY(far.lookThenMove.iterations < 100);
    // The moments controller's convergence test leaves up to about 1.5 mm (another compiler, the
    // sanitizer tree's clang, ends elsewhere inside it).
    QVERIFY(far.lookThenMove.residualMm < 2.0 && far.lookThenMove.residualDeg < 0.5);
    // Servoing from the start either never gets there (this tree: the matched features are
    // nearly collinear) or takes far longer (clang: 189 iterations against 19).
    QVERIFY(!far.direct.converged || 2 * far.lookThenMove.iterations < far.direct.iterations);
    // 60 deg away both converge; the move saves most of the iterations.
    const auto near = run({60, 40, 0.20});
    QVERIFY(near.lookThenMove.converged && near.direct.converged);
    QVERIFY(2 * near.lookThenMove.iterations < near.direct.iterations);
  }

  void benchJsonAndChecks() {
    bench::PoseBenchOptions o;
    o.viewsPerRadius = 1;
    o.lookThenMoveStarts = 1;
    o.scaleNoiseSensitivity = {0.10};
    if (const char* full = std::getenv("VISNAV_POSE_BENCH_FULL"); full && *full == '1')
      o = bench::PoseBenchOptions{};  // the full experiment, by hand (docs/look-then-move.md)
    const auto pose = bench::runPoseEstimationBench(o);
    QCOMPARE(int(pose["scale_noise"].size()), int(o.scaleNoiseSensitivity.size()));
    for (const char* m : {"sii", "sii_angles_only"})
      QVERIFY2(
          pose["scale_noise"][0].contains(m) && pose["scale_noise"][0][m]["radius_mm"].is_number(),
          m);
    for (const char* m : {"snn", "wann", "fsi", "sii", "sii_no_correction", "sii_no_m_estimator"})
      for (const char* k : {"azimuth_deg", "elevation_deg", "radius_mm", "great_circle_deg"})
        QVERIFY2(pose.contains(m) && pose[m].contains(k) && pose[m][k].is_number(), m);
    QCOMPARE(pose["sii"]["views"].get<int>(), 12 * o.viewsPerRadius);
    QCOMPARE(int(pose["look_then_move"]["runs"].size()), o.lookThenMoveStarts);
    const auto misses = bench::checkPose(pose);
    for (const auto& m : misses) qInfo("miss: %s", m.c_str());
    if (o.viewsPerRadius == 56) qInfo("%s", pose.dump(2).c_str());
    // The check names what it misses: a copy with a bad SII azimuth and a failed run.
    auto bad = pose;
    bad["sii"]["azimuth_deg"] = 5.0;
    bad["look_then_move"]["runs"][0]["look_then_move"]["converged"] = false;
    const auto badMisses = bench::checkPose(bad);
    const auto names = [&](const char* what) {
      return std::any_of(badMisses.begin(), badMisses.end(),
                         [&](const std::string& m) { return m.find(what) != std::string::npos; });
    };
    QVERIFY(names("pose.sii.azimuth_deg 5.000 > 0.820"));
    QVERIFY(names("did not converge"));
    QVERIFY(!bench::checkPose(nlohmann::json::object()).empty());
  }
};

QTEST_GUILESS_MAIN(TestLookThenMove)
#include "test_look_then_move.moc"
