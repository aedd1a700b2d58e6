// Closed-loop runs on the projected-feature camera and the free-flying camera (iteration
// protocol of issue 5: dt = 40 ms, 0.2 m/s and 30 deg/s per axis, 640x480, f = 600). The oracle's
// task-space error is recorded; the controllers see features only.

#include <QtTest>
#include <random>

#include "servo_fixtures.h"
#include "visnav/servo/ibvs_controller.h"
#include "visnav/servo/moments_controller.h"
#include "visnav/sim/servo_episode.h"

using namespace visnav;
using namespace visnav::testing;

namespace {

// 0.3 px, 0.5 deg orientation, 1 % scale per feature: with 1 deg the noise of the one reference
// capture alone biases the final roll by ~0.06 deg (1 sigma), too close to the 0.1 deg criterion.
const sim::FeatureNoise kNoise{0.3, 0.5, 0.01};

/// The first iteration at which |e_x| falls below 1 % of its initial value.
int firstBelowOnePercent(const sim::ServoEpisodeResult& r) {
  const double e0 = std::abs(r.trace.front().featureErrors.at(servo::kX));
  for (const auto& it : r.trace)
    if (!it.featureErrors.empty() && std::abs(it.featureErrors[servo::kX]) < 0.01 * e0)
      return it.iteration;
  return -1;
}

/// Smallest |x| (mm) of the oracle within +-1 iteration of `k`.
double xNear(const sim::ServoEpisodeResult& r, int k) {
  double best = 1e9;
  for (int i = std::max(0, k - 1); i <= std::min(int(r.trace.size()) - 1, k + 1); ++i)
    best = std::min(best, std::abs(r.trace[std::size_t(i)].task.translation.x()) * 1e3);
  return best;
}

void logResult(const char* what, const sim::ServoEpisodeResult& r) {
  qInfo(
      "%s: converged %d at %d (controller %d at %d), run %d, residual %.3f mm %.3f deg, "
      "distance growth %.1f %%, matches at start %d, %.3f ms/iteration %s",
      what, int(r.converged), r.iterations, int(r.controllerConverged), r.controllerIterations,
      r.iterationsRun, r.residualMm, r.residualDeg, 100 * r.maxDistanceGrowth, r.initialMatches,
      r.msPerIteration, r.failure.c_str());
  if (!r.trace.empty()) {
    const auto& l = r.trace.back();
    qInfo(
        "  last: t = (%.3f, %.3f, %.3f) mm, r = (%.3f, %.3f, %.3f) deg, e = (%.1e %.1e %.1e %.1e "
        "%.1e %.1e)",
        l.task.translation.x() * 1e3, l.task.translation.y() * 1e3, l.task.translation.z() * 1e3,
        l.task.rotation.x() / kDeg, l.task.rotation.y() / kDeg, l.task.rotation.z() / kDeg,
        l.featureErrors.size() == 6 ? l.featureErrors[0] : 0.0,
        l.featureErrors.size() == 6 ? l.featureErrors[1] : 0.0,
        l.featureErrors.size() == 6 ? l.featureErrors[2] : 0.0,
        l.featureErrors.size() == 6 ? l.featureErrors[3] : 0.0,
        l.featureErrors.size() == 6 ? l.featureErrors[4] : 0.0,
        l.featureErrors.size() == 6 ? l.featureErrors[5] : 0.0);
  }
}

}  // namespace

class TestClosedLoop : public QObject {
  Q_OBJECT

 private slots:
  void thesis4Dof() {
    // sec. 5.3.2: Delta x 20 mm, Delta z 40 mm, Delta gamma 25 deg, on a feature set skewed to
    // the right (as fig. 5.5) so the conventional centroid's f_x-T_z coupling shows. z is given
    // a slower loop than x (as after the thesis's tuning), which is when a coupled x lags.
    const auto k = servoCamera();
    const auto wMcd = desiredCamera(0.5);
    const auto start = sim::displacedCamera(wMcd, {0.02, 0.0, -0.04}, rotXYZ(0, 0, 25 * kDeg));
    const auto run = [&](servo::CentroidWeights w) {
      sim::ProjectedFeatureCamera cam(k, poster(150, 9, {0.15, 0, 0}, 0.3, 0.4), kNoise, 4);
      servo::MomentsControllerSettings s;
      s.moments.dofs = servo::MomentDofs::Four;
      s.moments.centroid = w;
      s.gains.kp = {2.5, 2.5, 1.0, 0, 0, 5.0};
      // Stop only inside the 0.5 mm this test asserts: the default z threshold (2e-3, ~1 mm at
      // 0.5 m) lets the run end anywhere below 1 mm (clang-14 stopped at 0.52 mm, gcc 0.17 mm).
      s.thresholds[2] = 1e-3;
      servo::MomentsController c(k, s);
      return sim::runServoEpisode(cam, c, wMcd, start);
    };
    const auto r = run(servo::CentroidWeights::Decoupled4Dof);
    logResult("4 DOF decoupled", r);
    QVERIFY2(r.converged, r.failure.c_str());
    const int k1 = firstBelowOnePercent(r);
    QVERIFY(k1 >= 0);
    double maxY = 0;
    for (const auto& it : r.trace) maxY = std::max(maxY, std::abs(it.task.translation.y()) * 1e3);
    qInfo("4 DOF decoupled: |e_x| < 1 %% at iteration %d, |x| there %.3f mm, max |y| %.3f mm", k1,
          xNear(r, k1), maxY);
    QVERIFY(xNear(r, k1) < 0.5);
    QVERIFY(maxY < 0.5);
    QVERIFY(r.residualMm < 0.5 && r.residualDeg < 0.5);
    // Negative control: with the conventional centroid (eq. 5.8) x lags behind z.
    const auto c = run(servo::CentroidWeights::Conventional);
    const int kc = firstBelowOnePercent(c);
    logResult("4 DOF conventional centroid", c);
    qInfo("4 DOF conventional: |e_x| < 1 %% at iteration %d, |x| there %.3f mm", kc, xNear(c, kc));
    QVERIFY(kc >= 0);
    QVERIFY(xNear(c, kc) > 0.5);
  }

  void thesis6DofHalfScale() {
    // thesis-6dof.json: desired 0.5 m in front of the poster; start offset (+0.20, +0.40, -0.30) m,
    // rotated Rx(5) Ry(-30) Rz(-30) about the desired camera's axes.
    const auto k = servoCamera();
    const auto wMcd = desiredCamera(0.5);
    const auto start =
        sim::displacedCamera(wMcd, {0.20, 0.40, -0.30}, rotXYZ(5 * kDeg, -30 * kDeg, -30 * kDeg));
    sim::ProjectedFeatureCamera cam(k, poster(), kNoise, 6);
    servo::MomentsController c(k);
    sim::ServoEpisodeSettings es;
    es.maxIterations = 1000;
    const auto r = sim::runServoEpisode(cam, c, wMcd, start, es);
    logResult("6 DOF thesis displacement, half scale", r);
    const auto ref = cam.exactView(wMcd);
    qInfo("reference features %zu, matched at the start %d", ref.ids.size(), r.initialMatches);
    QVERIFY2(r.converged, r.failure.c_str());
    QVERIFY(r.residualMm <= 1.0);
    QVERIFY(r.residualDeg <= 0.2);
  }

  void cameraRetreat170() {
    // retreat-170.json: pure 170 deg rotation about the optical axis.
    const auto k = servoCamera();
    const auto wMcd = desiredCamera(0.5);
    const auto start = sim::displacedCamera(wMcd, {0, 0, 0}, rotXYZ(0, 0, 170 * kDeg));
    sim::ServoEpisodeSettings es;
    es.maxIterations = 400;
    {
      sim::ProjectedFeatureCamera cam(k, poster(), kNoise, 8);
      servo::IbvsSettings s;
      s.depth = servo::IbvsDepth::Current;
      servo::IbvsController c(k, s);
      const auto r = sim::runServoEpisode(cam, c, wMcd, start, es);
      logResult("retreat 170: IBVS current depth", r);
      QVERIFY(r.maxDistanceGrowth >= 0.5);  // negative control: camera retreat
    }
    {
      sim::ProjectedFeatureCamera cam(k, poster(), kNoise, 8);
      servo::IbvsSettings s;
      s.depth = servo::IbvsDepth::Mean;
      servo::IbvsController c(k, s);
      logResult("retreat 170: IBVS mean depth", sim::runServoEpisode(cam, c, wMcd, start, es));
    }
    sim::ProjectedFeatureCamera cam(k, poster(), kNoise, 8);
    servo::MomentsController c(k);
    const auto r = sim::runServoEpisode(cam, c, wMcd, start, es);
    logResult("retreat 170: moments", r);
    QVERIFY2(r.converged, r.failure.c_str());
    QVERIFY(r.maxDistanceGrowth <= 0.05);
  }

  void robustnessSample() {
    // 20 seeded starts within +-10 cm x/y, +-15 cm z, +-20 deg alpha/beta, +-90 deg gamma (the
    // 100-start sets are in `visnav-cli bench servo`).
    const auto k = servoCamera();
    const auto wMcd = desiredCamera(0.5);
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> xy(-0.10, 0.10), z(-0.15, 0.15),
        ab(-20 * kDeg, 20 * kDeg), g(-90 * kDeg, 90 * kDeg);
    int ok = 0;
    for (int i = 0; i < 20; ++i) {
      const auto start =
          sim::displacedCamera(wMcd, {xy(rng), xy(rng), z(rng)}, rotXYZ(ab(rng), ab(rng), g(rng)));
      sim::ProjectedFeatureCamera cam(k, poster(), kNoise, 100 + std::uint64_t(i));
      servo::MomentsController c(k);
      sim::ServoEpisodeSettings es;
      es.keepTrace = false;
      const auto r = sim::runServoEpisode(cam, c, wMcd, start, es);
      if (r.converged)
        ++ok;
      else
        logResult(qPrintable(QString("robustness start %1 failed").arg(i)), r);
    }
    qInfo("robustness sample: %d / 20 converged", ok);
    QVERIFY(ok >= 18);
  }
};

QObject* makeClosedLoopTests() {
  return new TestClosedLoop;
}

#include "test_closed_loop.moc"
