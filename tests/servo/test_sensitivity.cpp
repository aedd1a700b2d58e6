// Sensitivity structure of the six moment errors (eq. 5.21 / B.14) by central finite differences
// of projected features: twist in the roll-compensated frame, translation columns in units of
// z*, rotation columns in rad (errata eq. 5.21 / B.14). Negative controls: the conventional
// centroid (eq. 5.8) couples f_x with T_z; a twist in the raw camera frame couples f_x with T_y.

#include <QtTest>
#include <random>
#include <sstream>

#include "servo_fixtures.h"

using namespace visnav;
using namespace visnav::testing;

namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
constexpr double kZStar = 0.5;

Eigen::Isometry3d twistStep(int dof, double h) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  if (dof < 3) {
    m.translation()(dof) = h * kZStar;
  } else {
    m.linear() = Eigen::AngleAxisd(h, Eigen::Vector3d::Unit(dof - 3)).toRotationMatrix();
  }
  return m;
}

/// Column j = d e / d xi_j at wMc; xi in the roll-compensated frame V (wMv = wMc Rz(-Delta
/// f_gamma)) or, with rollCompensated = false, in the camera frame.
Matrix6 sensitivity(const sim::ProjectedFeatureCamera& cam, const Eigen::Isometry3d& wMcd,
                    const Eigen::Isometry3d& wMc, const servo::GenericMomentsSettings& s,
                    bool rollCompensated = true) {
  const double roll = rollCompensated ? exactMoments(cam, wMcd, wMc, s).deltaFGamma : 0.0;
  Eigen::Isometry3d rz = Eigen::Isometry3d::Identity();
  rz.linear() = Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Isometry3d wMv = wMc * rz.inverse();
  const double h = 1e-4;
  Matrix6 j;
  for (int d = 0; d < 6; ++d) {
    const auto ep = exactMoments(cam, wMcd, wMv * twistStep(d, h) * rz, s).e;
    const auto em = exactMoments(cam, wMcd, wMv * twistStep(d, -h) * rz, s).e;
    for (int i = 0; i < 6; ++i) j(i, d) = (ep[std::size_t(i)] - em[std::size_t(i)]) / (2 * h);
  }
  return j;
}

bool named(int i, int j) {
  return (i == servo::kX && j == servo::kBeta) || (i == servo::kY && j == servo::kAlpha) ||
         (i == servo::kAlpha && j == servo::kBeta) || (i == servo::kBeta && j == servo::kAlpha);
}

/// Largest |J_ij| / |J_ii| over the off-diagonal entries that are not named couplings, per row.
Eigen::Matrix<double, 6, 1> worstRatios(const Matrix6& j) {
  Eigen::Matrix<double, 6, 1> r = Eigen::Matrix<double, 6, 1>::Zero();
  for (int i = 0; i < 6; ++i)
    for (int c = 0; c < 6; ++c)
      if (c != i && !named(i, c)) r(i) = std::max(r(i), std::abs(j(i, c)) / std::abs(j(i, i)));
  return r;
}

QString show(const Matrix6& j) {
  std::ostringstream os;
  os.precision(3);
  os << std::fixed << "        T_x/z*   T_y/z*   T_z/z*   w_alpha  w_beta   w_gamma\n";
  const char* rows[] = {"e_x    ", "e_y    ", "e_z    ", "e_alpha", "e_beta ", "e_gamma"};
  for (int i = 0; i < 6; ++i) {
    os << rows[i];
    for (int c = 0; c < 6; ++c) os << " " << (j(i, c) >= 0 ? " " : "") << j(i, c) << " ";
    os << "\n";
  }
  return QString::fromStdString(os.str());
}

}  // namespace

class TestSensitivity : public QObject {
  Q_OBJECT

 private slots:
  void structureAtDesiredPose() {
    // The poster fills the image (0.6 x 0.4 m at 0.5 m), centroid at the principal point.
    sim::ProjectedFeatureCamera cam(servoCamera(), poster(300, 21), noNoise(), 1);
    const auto wMcd = desiredCamera(kZStar);
    const Matrix6 j = sensitivity(cam, wMcd, wMcd, {});
    qInfo().noquote() << "sensitivity at the desired pose (6-DOF weights):\n" << show(j);
    const auto r = worstRatios(j);
    for (int i = 0; i < 5; ++i) QVERIFY2(r(i) <= 0.05, qPrintable(show(j)));
    QVERIFY2(r(servo::kGamma) <= 0.15, qPrintable(show(j)));
    for (int i = 0; i < 6; ++i) QVERIFY(std::abs(j(i, i) - 1.0) < 0.1);  // errors ~ pose errors
  }

  void structureAtPerturbedPoses() {
    sim::ProjectedFeatureCamera cam(servoCamera(), poster(300, 21), noNoise(), 1);
    const auto wMcd = desiredCamera(kZStar);
    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> t(-0.0075, 0.0075), tilt(-2 * kDeg, 2 * kDeg),
        roll(-7.5 * kDeg, 7.5 * kDeg);
    double worst = 0;
    for (int k = 0; k < 20; ++k) {
      const auto wMc = sim::displacedCamera(wMcd, {t(rng), t(rng), t(rng)},
                                            rotXYZ(tilt(rng), tilt(rng), roll(rng)));
      const sim::ProjectedFeatureCamera sub(
          servoCamera(), visibleSubset(cam.scene(), servoCamera(), wMc, 5.0), noNoise(), 1);
      const Matrix6 j = sensitivity(sub, wMcd, wMc, {});
      const double w = worstRatios(j).maxCoeff();
      if (w > worst) worst = w;
      QVERIFY2(w <= 0.15, qPrintable(QString("pose %1: %2\n").arg(k).arg(w) + show(j)));
    }
    qInfo("20 perturbed poses: worst off-diagonal (not named) %.1f %% of the diagonal",
          100 * worst);
  }

  void conventionalCentroidCouplesWithDepth() {
    // Negative control on a skewed feature set (features only in the right half, centroid
    // ~160 px right of the principal point, like fig. 5.5).
    sim::ProjectedFeatureCamera cam(servoCamera(), poster(150, 5, {0.15, 0, 0}, 0.3, 0.4),
                                    noNoise(), 1);
    const auto wMcd = desiredCamera(kZStar);
    servo::GenericMomentsSettings weighted, conventional;
    conventional.centroid = servo::CentroidWeights::Conventional;
    const Matrix6 jw = sensitivity(cam, wMcd, wMcd, weighted);
    const Matrix6 jc = sensitivity(cam, wMcd, wMcd, conventional);
    qInfo().noquote() << "skewed set, 6-DOF weights (no bound):\n"
                      << show(jw) << "skewed set, conventional centroid eq. 5.8:\n"
                      << show(jc);
    const double cw = std::abs(jw(servo::kX, servo::kZ) / jw(servo::kX, servo::kX));
    const double cc = std::abs(jc(servo::kX, servo::kZ) / jc(servo::kX, servo::kX));
    qInfo("f_x - T_z coupling: weighted %.1f %%, conventional %.1f %%", 100 * cw, 100 * cc);
    QVERIFY(cc >= 0.20);
    QVERIFY(cw <= 0.05);
  }

  void rawCameraFrameTwistCouplesXY() {
    // errata eq. 5.21: after the roll back-rotation the moments respond in the roll-compensated
    // frame; a twist in the raw camera frame couples f_x with T_y by ~sin(roll).
    sim::ProjectedFeatureCamera cam(servoCamera(), poster(300, 21), noNoise(), 1);
    const auto wMcd = desiredCamera(kZStar);
    const auto wMc = sim::displacedCamera(wMcd, {0, 0, 0}, rotXYZ(0, 0, 12 * kDeg));
    const Matrix6 jv = sensitivity(cam, wMcd, wMc, {}, true);
    const Matrix6 jc = sensitivity(cam, wMcd, wMc, {}, false);
    const double cv = std::abs(jv(servo::kX, servo::kY) / jv(servo::kX, servo::kX));
    const double cr = std::abs(jc(servo::kX, servo::kY) / jc(servo::kX, servo::kX));
    qInfo("roll 12 deg, f_x - T_y coupling: roll-compensated frame %.1f %%, camera frame %.1f %%",
          100 * cv, 100 * cr);
    QVERIFY(cv <= 0.05);
    QVERIFY(cr >= 0.12);
  }
};

QObject* makeSensitivityTests() {
  return new TestSensitivity;
}

#include "test_sensitivity.moc"
