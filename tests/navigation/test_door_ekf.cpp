// Door EKF (sec. 3.2 b): bearing-only localization of a door on odometry, initialised from two
// detections by triangulation. Synthetic drive past a door with noisy post bearings and noisy
// odometry; the estimate is compared with the truth. Negative controls: one detection cannot
// initialise, no parallax cannot initialise, odometry with a wrong scale diverges.

#include <QtTest>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "visnav/navigation/door_ekf.h"

using namespace visnav;
using namespace visnav::navigation;
using geometry::RobotPose;

namespace {

// The door: centre (1.2, 5.0) in W on the corridor's left wall, width 0.9; its frame D has
// z_D = +x_W (away from the corridor) and x_D = -z_W (the post at z = 4.55 is the left one).
const Eigen::Vector2d kCentre(1.2, 5.0);
constexpr double kPhiD = M_PI / 2, kWidth = 0.9;

RobotPose inDoor(const RobotPose& w) {
  const Eigen::Vector2d rel = Eigen::Vector2d(w.x, w.z) - kCentre;
  const Eigen::Vector2d xD(std::cos(kPhiD), -std::sin(kPhiD)), zD(std::sin(kPhiD), std::cos(kPhiD));
  return {rel.dot(xD), rel.dot(zD), geometry::wrapAngle(w.theta - kPhiD)};
}

struct Run {
  double posError = 0.0;    ///< |robot position in D - truth| at the end, m
  double widthError = 0.0;  ///< m
  double meanNis = 0.0;
  int rejected = 0;
  bool initialised = false;
  double nees = 0.0;  ///< normalised estimation error squared (x, z, theta, w) at the end
};

/// Drives from z = 2 to z = 4.9 along x = 0.1 sin(z) (weaving), 4 cm per step, seeing the door
/// every step with bearing noise sigma; odometry integrates the true increments with noise, and
/// scaled by `odometryScale` (1 = right).
Run drive(std::uint64_t seed, double odometryScale, double sigma = 0.006) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  DoorEkfOptions o;
  o.bearingSigma = sigma;
  DoorEkf ekf(o);
  RobotPose truth{0.1 * std::sin(2.0), 2.0, 0.0}, odo{0, 0, 0.3};
  Run r;
  double nisSum = 0;
  int nisN = 0;
  for (int i = 0; i <= 72; ++i) {
    if (i > 0) {
      const double z = 2.0 + 0.04 * i;
      RobotPose next{0.1 * std::sin(z), z, 0.0};
      // Turn towards the next point, then drive straight to it.
      next.theta = std::atan2(next.x - truth.x, next.z - truth.z);
      const double fwd = std::hypot(next.x - truth.x, next.z - truth.z);
      const double dth = geometry::wrapAngle(next.theta - truth.theta);
      // The odometry's noisy, maybe mis-scaled reading of the same increment.
      const double mf = odometryScale * fwd * (1 + 0.01 * n01(rng));
      const double mth = dth + 0.01 * std::abs(dth) * n01(rng) + 0.005 * fwd * n01(rng);
      odo.theta = geometry::wrapAngle(odo.theta + mth);
      odo.x += mf * std::sin(odo.theta);
      odo.z += mf * std::cos(odo.theta);
      truth = next;
    }
    auto b = predictDoorBearings(inDoor(truth), kWidth);
    b.left += sigma * n01(rng);
    b.right += sigma * n01(rng);
    ekf.step(odo, b);
    if (ekf.initialised() && ekf.updates() > 0) {
      nisSum += ekf.lastNis();
      ++nisN;
    }
  }
  r.initialised = ekf.initialised();
  if (!r.initialised) return r;
  const auto e = *ekf.estimate();
  const RobotPose t = inDoor(truth);
  r.posError = std::hypot(e.robotInDoor.x - t.x, e.robotInDoor.z - t.z);
  r.widthError = std::abs(e.width - kWidth);
  r.meanNis = nisN ? nisSum / nisN : 0.0;
  r.rejected = ekf.rejectedUpdates();
  Eigen::Vector4d err(e.robotInDoor.x - t.x, e.robotInDoor.z - t.z,
                      geometry::wrapAngle(e.robotInDoor.theta - t.theta), e.width - kWidth);
  r.nees = err.dot(e.covariance.ldlt().solve(err));
  return r;
}

}  // namespace

class TestDoorEkf : public QObject {
  Q_OBJECT
 private slots:
  void measurementModelMatchesGeometry() {
    // Facing the door head-on from 2 m: posts at +-atan(0.45 / 2).
    const auto b = predictDoorBearings({0, -2, 0}, 0.9);
    QVERIFY(std::abs(b.left - std::atan2(0.45, 2)) < 1e-12);
    QVERIFY(std::abs(b.right + std::atan2(0.45, 2)) < 1e-12);
  }

  void convergesOnSyntheticBearings() {
    std::vector<double> pos, width, nees, nis;
    const int runs = 30;
    for (int s = 0; s < runs; ++s) {
      const Run r = drive(100 + s, 1.0);
      QVERIFY(r.initialised);
      pos.push_back(r.posError);
      width.push_back(r.widthError);
      nees.push_back(r.nees);
      nis.push_back(r.meanNis);
    }
    const auto mean = [](const std::vector<double>& v) {
      return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
    };
    const auto quantile = [](std::vector<double> v, double q) {
      std::sort(v.begin(), v.end());
      return v[std::size_t(q * double(v.size() - 1))];
    };
    qInfo(
        "good odometry, %d runs: position error mean %.3f m, p90 %.3f, max %.3f; width error "
        "mean %.3f m; median NEES %.2f (4 dof); mean NIS %.2f (2 dof)",
        runs, mean(pos), quantile(pos, 0.9), quantile(pos, 1.0), mean(width), quantile(nees, 0.5),
        mean(nis));
    QVERIFY(mean(pos) < 0.05);
    QVERIFY(quantile(pos, 0.9) < 0.08);
    QVERIFY(quantile(pos, 1.0) < 0.25);
    QVERIFY(mean(width) < 0.03);
    // A consistent filter: NEES near its dof (4) and NIS near 2 for most runs.
    QVERIFY(quantile(nees, 0.5) < 8.0);
    QVERIFY(mean(nis) < 4.0);
  }

  void oneDetectionCannotInitialise() {
    DoorEkf ekf;
    QVERIFY(!ekf.step({0, 0, 0}, DoorBearings{0.3, 0.1}));
    QVERIFY(!ekf.initialised());
    QVERIFY(!ekf.estimate());
    QVERIFY(QString::fromStdString(ekf.lastRejection()).contains("second"));
    // Odometry alone does not initialise either.
    QVERIFY(ekf.step({0, 0.5, 0}, std::nullopt));
    QVERIFY(!ekf.initialised());
    // A second detection from the same viewpoint has no parallax.
    QVERIFY(!ekf.step({0, 0.5, 0}, DoorBearings{0.3, 0.1}));
    QVERIFY(!ekf.step({0, 0.5, 0}, DoorBearings{0.3, 0.1}));
    QVERIFY(!ekf.initialised());
    QVERIFY(QString::fromStdString(ekf.lastRejection()).contains("parallax"));
  }

  void wrongOdometryDiverges() {
    // Bearings alone fix the door only up to scale; the odometry supplies it. Odometry that
    // reads 1.5x the true distance therefore yields a door 1.5x too wide and too far away.
    double sumPos = 0, sumWidth = 0, sumNis = 0;
    const int runs = 10;
    for (int s = 0; s < runs; ++s) {
      const Run r = drive(100 + s, 1.5);
      sumPos += r.posError;
      sumWidth += r.widthError;
      sumNis += r.meanNis;
    }
    qInfo(
        "odometry scaled by 1.5: mean position error %.3f m, mean width error %.3f m, mean NIS "
        "%.2f",
        sumPos / runs, sumWidth / runs, sumNis / runs);
    QVERIFY(sumPos / runs > 0.25);
    QVERIFY(sumWidth / runs > 0.3);
  }
};

QTEST_GUILESS_MAIN(TestDoorEkf)
#include "test_door_ekf.moc"
