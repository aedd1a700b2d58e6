// Moments one by one: the circular roll (errata eq. 5.1) against the literal plain mean, the
// back-rotation (eq. 5.2), the centroid weights' constraints (eq. 5.14, 5.19) and the loop gain's
// independence of the number of matches (errata eq. 5.16, literal normalisation as the negative
// control), and holding still with too few features.

#include <QtTest>
#include <random>

#include "servo_fixtures.h"
#include "visnav/servo/ibvs_controller.h"
#include "visnav/servo/moments_controller.h"
#include "visnav/servo/roll_moment.h"
#include "visnav/servo/weighted_centroid.h"

using namespace visnav;
using namespace visnav::testing;

class TestMoments : public QObject {
  Q_OBJECT

 private slots:
  void rollIsCircularNearHalfTurn() {
    // Roll the camera by 170 deg about its optical axis: every orientation turns by -170 deg.
    const auto k = servoCamera();
    sim::ProjectedFeatureCamera cam(k, poster(), {0.3, 1.0, 0.01}, 3);
    const auto wMcd = desiredCamera();
    const auto wMc = sim::displacedCamera(wMcd, {0, 0, 0}, rotXYZ(0, 0, 170 * kDeg));
    const auto ref = cam.view(wMcd);
    const auto cur = cam.view(wMc);
    const auto matches = sim::matchByIdentity(cur, ref);
    QVERIFY(matches.size() > 50);
    const auto pairs = servo::matchedPairs(cur.features, ref.features, matches, k);
    const auto roll = servo::rollError(pairs.orientationChangeDeg);
    QVERIFY(roll.has_value());
    QVERIFY2(std::abs(*roll / kDeg - 170.0) < 1.0, qPrintable(QString::number(*roll / kDeg)));
    // Negative control: eq. 5.1 literally (plain mean of orientations in [0, 360)).
    std::vector<double> pc, pr;
    for (const auto& m : matches) {
      pc.push_back(cur.features.features[std::size_t(m.query)].phi);
      pr.push_back(ref.features.features[std::size_t(m.train)].phi);
    }
    const double literal = servo::literalRollError(pc, pr) / kDeg;
    qInfo("roll 170 deg: circular %.2f deg, literal plain mean %.2f deg", *roll / kDeg, literal);
    QVERIFY(std::abs(servo::literalRollError(pc, pr) / kDeg - 170.0) > 20.0);
  }

  void backRotationUndoesRoll() {
    const auto k = servoCamera();
    sim::ProjectedFeatureCamera cam(k, poster(), noNoise(), 3);
    const auto wMcd = desiredCamera();
    const auto wMc = sim::displacedCamera(wMcd, {0, 0, 0}, rotXYZ(0, 0, 25 * kDeg));
    const auto ref = cam.exactView(wMcd), cur = cam.exactView(wMc);
    const auto pairs =
        servo::matchedPairs(cur.features, ref.features, sim::matchByIdentity(cur, ref), k);
    const auto roll = servo::rollError(pairs.orientationChangeDeg);
    QVERIFY(roll && std::abs(*roll - 25 * kDeg) < 1e-3);
    const auto back = servo::backRotate(pairs.current, *roll);  // eq. 5.2
    double worst = 0;
    for (std::size_t i = 0; i < back.size(); ++i)
      worst = std::max(worst, (back[i] - pairs.reference[i]).norm());
    QVERIFY2(worst < 0.05, qPrintable(QString::number(worst)));
  }

  void centroidWeightsMeetConstraints() {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> du(-100, 300), dv(-200, 100);
    std::vector<double> u, v, uv;
    for (int i = 0; i < 30; ++i) {
      u.push_back(du(rng));
      v.push_back(dv(rng));
      uv.push_back(u.back() * v.back());
    }
    const auto w4 = servo::centroidWeights(u, uv, servo::CentroidWeights::Decoupled4Dof);
    const auto w6 = servo::centroidWeights(u, uv, servo::CentroidWeights::Decoupled6Dof);
    double s4 = 0, c4 = 0, s6 = 0, c6 = 0, p6 = 0;
    for (int i = 0; i < 30; ++i) {
      s4 += w4.w[i];
      c4 += w4.w[i] * u[i];  // eq. 5.11
      s6 += w6.w[i];
      c6 += w6.w[i] * u[i];
      p6 += w6.w[i] * uv[i];  // eq. 5.17
    }
    QVERIFY(!w4.degenerate && !w6.degenerate);
    QVERIFY(std::abs(s4 - 1) < 1e-9 && std::abs(s6 - 1) < 1e-9);
    QVERIFY(std::abs(c4) < 1e-6 && std::abs(c6) < 1e-6);
    QVERIFY(std::abs(p6) < 1e-3);
  }

  void loopGainIndependentOfMatchCount() {
    // d e_x / d T_x (units of z*) with 10 and with 40 matches: equal with sum w = 1 (errata eq.
    // 5.16), about 4x apart with the literal w * mean|w| (negative control).
    const auto k = servoCamera();
    const auto wMcd = desiredCamera();
    const auto gain = [&](int n, servo::WeightNormalisation norm) {
      sim::ProjectedFeatureCamera cam(k, poster(n, 11, {0, 0, 0}, 0.5, 0.36), noNoise(), 1);
      servo::GenericMomentsSettings s;
      s.normalisation = norm;
      const double h = 1e-3 * 0.5;
      const auto ep = exactMoments(
          cam, wMcd, sim::displacedCamera(wMcd, {h, 0, 0}, Eigen::Matrix3d::Identity()), s);
      const auto em = exactMoments(
          cam, wMcd, sim::displacedCamera(wMcd, {-h, 0, 0}, Eigen::Matrix3d::Identity()), s);
      return (ep.e[servo::kX] - em.e[servo::kX]) / 2e-3;
    };
    const double g10 = gain(10, servo::WeightNormalisation::UnitSum);
    const double g40 = gain(40, servo::WeightNormalisation::UnitSum);
    const double l10 = gain(10, servo::WeightNormalisation::ThesisLiteral);
    const double l40 = gain(40, servo::WeightNormalisation::ThesisLiteral);
    qInfo("d e_x / d T_x: sum w = 1: %.4f (10 matches), %.4f (40); literal eq. 5.16: %.5f, %.5f",
          g10, g40, l10, l40);
    QVERIFY(std::abs(g10 / g40 - 1.0) < 0.05);
    QVERIFY(std::abs(g10 - 1.0) < 0.05);
    QVERIFY(l10 / l40 > 2.5);
  }

  void noiseFloorAtDesiredPose() {
    // The image errors' spread over noisy views at the desired pose (0.3 px, 1 deg, 1 % scale
    // noise, 300 poster features) stays below the default convergence thresholds.
    const auto k = servoCamera();
    sim::ProjectedFeatureCamera cam(k, poster(), {0.3, 1.0, 0.01}, 17);
    const auto wMcd = desiredCamera();
    const auto ref = cam.view(wMcd);
    std::array<double, 6> s{}, s2{};
    const int n = 40;
    for (int i = 0; i < n; ++i) {
      const auto cur = cam.view(wMcd);
      const auto pairs =
          servo::matchedPairs(cur.features, ref.features, sim::matchByIdentity(cur, ref), k);
      const auto e = servo::momentErrors(pairs, {});
      QVERIFY(e.valid);
      for (int d = 0; d < 6; ++d) {
        s[d] += e.e[d];
        s2[d] += e.e[d] * e.e[d];
      }
    }
    const servo::MomentsControllerSettings defaults;
    for (int d = 0; d < 6; ++d) {
      const double rms = std::sqrt(s2[d] / n);
      qInfo("noise floor dof %d: rms %.2e (mean %.2e), threshold %.1e", d, rms, s[d] / n,
            defaults.thresholds[d]);
      QVERIFY(rms < 0.5 * defaults.thresholds[d]);
    }
  }

  void holdsStillWithTooFewFeatures() {
    const auto k = servoCamera();
    servo::MomentsController moments(k);
    servo::IbvsController ibvs(k);
    vision::FeatureSet empty;
    for (servo::VisualServoController* c : {static_cast<servo::VisualServoController*>(&moments),
                                            static_cast<servo::VisualServoController*>(&ibvs)}) {
      const auto out = c->compute(empty, empty, {});
      QVERIFY(out.state == servo::ServoState::HoldingStill);
      QVERIFY(!out.reason.empty());
      QVERIFY(out.twist.isZero());
    }
    // Two features: below 3 for 6-DOF moments and 4 for IBVS; a NaN feature is dropped.
    vision::FeatureSet a, b;
    a.features = {{100, 100, 10, 3}, {200, 150, 20, 3}, {NAN, 150, 20, 3}};
    b.features = {{110, 100, 12, 3}, {210, 150, 22, 3}, {220, 150, 20, 3}};
    const std::vector<vision::FeatureMatch> m{
        {0, 0, 0, 1}, {1, 1, 0, 1}, {2, 2, 0, 1}, {5, 9, 0, 1}};
    for (servo::VisualServoController* c : {static_cast<servo::VisualServoController*>(&moments),
                                            static_cast<servo::VisualServoController*>(&ibvs)}) {
      const auto out = c->compute(a, b, m);
      QVERIFY(out.state == servo::ServoState::HoldingStill);
      QCOMPARE(out.matches, 2);
      QVERIFY2(out.reason.find("too few") != std::string::npos, out.reason.c_str());
      QVERIFY(out.twist.v.allFinite() && out.twist.w.allFinite() && out.twist.isZero());
    }
  }

  // A matched subset on one image row (the thin strip two views of a sphere share): f_alpha's
  // pair weights vanish and the tilts are unobservable. By default the controller holds still
  // (the negative control); with servoWithoutTilt it servoes x, y, z and gamma with the tilt
  // commands at zero, and never reports convergence while the tilts stay unobserved.
  void servoesWithoutTheTiltsOnAStrip() {
    const auto k = servoCamera();
    vision::FeatureSet ref, cur, plane;
    std::vector<vision::FeatureMatch> m;
    for (int i = 0; i < 20; ++i) {
      const float u = 100.f + 23.f * float(i);
      ref.features.push_back({u, 240.f, 0.f, 4.f});
      cur.features.push_back({u + 12.f, 240.f, 0.f, 4.f});  // the strip shifted 12 px right
      plane.features.push_back({u, 100.f + 17.f * float(i % 5), 0.f, 4.f});
      m.push_back({i, i, 0.f, 1.f});
    }
    servo::MomentsController hold(k);
    const auto held = hold.compute(cur, ref, m);
    QVERIFY(held.state == servo::ServoState::HoldingStill);
    QVERIFY2(held.reason.find("tilt") != std::string::npos, held.reason.c_str());
    QVERIFY(held.twist.isZero());

    servo::MomentsControllerSettings cs;
    cs.moments.servoWithoutTilt = true;
    servo::MomentsController strip(k, cs);
    const auto out = strip.compute(cur, ref, m);
    QVERIFY(out.state == servo::ServoState::Servoing);
    QVERIFY(!strip.lastErrors().tiltObservable);
    QCOMPARE(out.featureErrors[3], 0.0);
    QCOMPARE(out.featureErrors[4], 0.0);
    QVERIFY2(out.featureErrors[0] < -0.015, qPrintable(QString::number(out.featureErrors[0])));
    QVERIFY(out.twist.v.x() > 0.0);  // towards the reference: the features move left
    QVERIFY(std::abs(out.twist.w.x()) < 1e-12 && std::abs(out.twist.w.y()) < 1e-12);
    // At the reference with the strip: no convergence; with a spread set: after 10 cycles.
    strip.reset();
    for (int i = 0; i < 30; ++i)
      QVERIFY(strip.compute(ref, ref, m).state != servo::ServoState::Converged);
    strip.reset();
    int converged = -1;
    for (int i = 0; i < 30 && converged < 0; ++i)
      if (strip.compute(plane, plane, m).state == servo::ServoState::Converged) converged = i;
    QCOMPARE(converged, 9);
  }

  void cuboidShowsOnlyFacesTowardsTheCamera() {
    // A 0.2 x 0.3 x 0.1 m product box 0.5 m in front of the camera: only its front face is seen.
    const auto k = servoCamera();
    const auto scene = sim::texturedCuboid({0.2, 0.3, 0.1}, 40, 3);
    sim::ProjectedFeatureCamera cam(k, scene, noNoise(), 1);
    const auto view = cam.exactView(desiredCamera(0.5));
    QVERIFY(view.ids.size() > 30);
    for (int id : view.ids) QVERIFY(id < 40);  // the first face is the front (normal -z)
  }

  void saturationKeepsDirection() {
    servo::CameraTwist t;
    t.v = Eigen::Vector3d(0.8, -0.1, 0.0);
    t.w = Eigen::Vector3d(0, 0, 0.1);
    const auto s = servo::saturate(t, {});
    QVERIFY(std::abs(s.v.x() - 0.2) < 1e-12);
    QVERIFY(std::abs(s.v.y() + 0.025) < 1e-12);
    t.v.x() = NAN;
    QVERIFY(servo::saturate(t, {}).isZero());
  }
};

QObject* makeMomentTests() {
  return new TestMoments;
}

#include "test_moments.moc"
