// Visual servoing on a virtual camera plane (table 5.2) on the projected-feature camera: the
// homography decomposition with the known normal, the 6-DOF thesis displacement at half scale
// (issue 5: residual <= 0.5 mm / 0.05 deg) and holding still with too few features.

#include <QtTest>

#include "servo_fixtures.h"
#include "visnav/servo/virtual_plane_controller.h"
#include "visnav/sim/servo_episode.h"

using namespace visnav;
using namespace visnav::testing;

namespace {
const sim::FeatureNoise kNoise{0.3, 0.5, 0.01};  // as test_closed_loop.cpp

Eigen::Isometry3d thesis6DofStart(const Eigen::Isometry3d& wMcd) {
  return sim::displacedCamera(wMcd, {0.20, 0.40, -0.30}, rotXYZ(5 * kDeg, -30 * kDeg, -30 * kDeg));
}
}  // namespace

class TestVirtualPlane : public QObject {
  Q_OBJECT

 private slots:
  void decompositionPicksTheKnownNormal() {
    // Exact views: the chosen rotation is the true cRr, the chosen normal the poster's.
    const auto k = servoCamera();
    const auto wMcd = desiredCamera(0.5);
    const sim::ProjectedFeatureCamera cam(k, poster(), noNoise(), 1);
    for (const auto& start :
         {thesis6DofStart(wMcd), sim::displacedCamera(wMcd, {0.03, -0.02, 0.05},
                                                      rotXYZ(-8 * kDeg, 6 * kDeg, 40 * kDeg))}) {
      const auto ref = cam.exactView(wMcd);
      const auto cur = cam.exactView(start);
      const auto pairs =
          servo::matchedPairs(cur.features, ref.features, sim::matchByIdentity(cur, ref), k);
      const auto est = servo::virtualPlaneErrors(pairs, k, {});
      QVERIFY2(est.valid, est.reason.c_str());
      const Eigen::Matrix3d truth = (start.inverse() * wMcd).linear();  // cRr
      const double err = Eigen::AngleAxisd(est.rotation.transpose() * truth).angle() / kDeg;
      qInfo("decomposition: %d matches, rotation error %.2e deg, normal (%.3f %.3f %.3f)",
            est.matches, err, est.normal.x(), est.normal.y(), est.normal.z());
      QVERIFY(err < 1e-3);
      QVERIFY(est.normal.z() > 0.99);
      // the rotation errors are theta u of rRc, the oracle's convention
      const auto task = sim::taskSpaceError(wMcd, start);
      QVERIFY(std::abs(est.e[servo::kGamma] - task.rotation.z()) < 1e-5);
    }
  }

  void thesis6DofHalfScale() {
    // thesis-6dof.json with the virtual-plane controller; issue 5: <= 0.5 mm / 0.05 deg.
    const auto k = servoCamera();
    const auto wMcd = desiredCamera(0.5);
    sim::ProjectedFeatureCamera cam(k, poster(), kNoise, 6);
    servo::VirtualPlaneController c(k);
    sim::ServoEpisodeSettings es;
    es.maxIterations = 1000;
    const auto r = sim::runServoEpisode(cam, c, wMcd, thesis6DofStart(wMcd), es);
    const auto& l = r.trace.back();
    qInfo(
        "virtual plane, 6 DOF half scale: converged %d at %d (controller %d at %d), run %d, "
        "residual %.3f mm %.4f deg, distance growth %.1f %%, matches at start %d, %.3f ms/it; "
        "last t = (%.3f %.3f %.3f) mm %s",
        int(r.converged), r.iterations, int(r.controllerConverged), r.controllerIterations,
        r.iterationsRun, r.residualMm, r.residualDeg, 100 * r.maxDistanceGrowth, r.initialMatches,
        r.msPerIteration, l.task.translation.x() * 1e3, l.task.translation.y() * 1e3,
        l.task.translation.z() * 1e3, r.failure.c_str());
    int held = 0;
    for (const auto& it : r.trace) held += it.state == servo::ServoState::HoldingStill ? 1 : 0;
    qInfo("  held still in %d iterations; last state %s, note '%s'", held,
          servo::toString(l.state).c_str(), l.reason.c_str());
    if (l.featureErrors.size() == 6)
      qInfo("  last errors e = (%.1e %.1e %.1e %.1e %.1e %.1e)", l.featureErrors[0],
            l.featureErrors[1], l.featureErrors[2], l.featureErrors[3], l.featureErrors[4],
            l.featureErrors[5]);
    QVERIFY2(r.converged, r.failure.c_str());
    QVERIFY(r.residualMm <= 0.5);
    QVERIFY(r.residualDeg <= 0.05);
  }

  void tooFewFeaturesHoldsStill() {
    const auto k = servoCamera();
    const auto wMcd = desiredCamera(0.5);
    const sim::ProjectedFeatureCamera cam(k, poster(), noNoise(), 1);
    const auto ref = cam.exactView(wMcd);
    const auto cur = cam.exactView(thesis6DofStart(wMcd));
    auto m = sim::matchByIdentity(cur, ref);
    QVERIFY(m.size() > 10);
    m.resize(3);
    servo::VirtualPlaneController c(k);
    const auto out = c.compute(cur.features, ref.features, m);
    QVERIFY(out.state == servo::ServoState::HoldingStill);
    QVERIFY(out.twist.isZero());
    QCOMPARE(out.matches, 3);
    qInfo("3 matches: %s", out.reason.c_str());
    QVERIFY(out.reason.find("too few") != std::string::npos);
    // collinear points: no homography, still holding and saying why
    auto line = cur;
    for (std::size_t i = 0; i < 6; ++i) line.features.features[i].v = 240.f;
    const auto all = sim::matchByIdentity(cur, ref);
    const std::vector<vision::FeatureMatch> six(all.begin(), all.begin() + 6);
    const auto o2 = c.compute(line.features, ref.features, six);
    qInfo("6 collinear current points: state %s, %s", servo::toString(o2.state).c_str(),
          o2.reason.c_str());
    QVERIFY(std::isfinite(o2.twist.v.norm()) && std::isfinite(o2.twist.w.norm()));
  }
};

QObject* makeVirtualPlaneTests() {
  return new TestVirtualPlane;
}

#include "test_virtual_plane.moc"
