// Hand-eye calibration (core/calibration/hand_eye.h): synthetic pose pairs from a known
// camera-to-tool transform X with seeded noise on both the robot's and the camera's poses, the
// refusal of degenerate motions, the pose-pair and extrinsics files and their errors.

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>

#include "visnav/calibration/calibration_files.h"
#include "visnav/calibration/hand_eye.h"

using namespace visnav;
using calibration::PosePair;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Isometry3d pose(const Eigen::Vector3d& t, const Eigen::Matrix3d& r) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() = r;
  m.translation() = t;
  return m;
}

/// The true X: the camera 4 cm above and 6 cm ahead of the tool, turned 90 deg and tilted.
Eigen::Isometry3d trueX() {
  return pose({0.04, -0.012, 0.061},
              (Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitZ()) *
               Eigen::AngleAxisd(8 * kDeg, Eigen::Vector3d::UnitX()))
                  .toRotationMatrix());
}

Eigen::Matrix3d smallRotation(std::mt19937& rng, double sigmaRad) {
  std::normal_distribution<double> n(0.0, sigmaRad);
  const Eigen::Vector3d v(n(rng), n(rng), n(rng));
  if (v.norm() == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(v.norm(), v.normalized()).toRotationMatrix();
}

struct Noise {
  double toolDeg = 0.05, toolMm = 0.2;      // an arm's repeatability
  double cameraDeg = 0.05, cameraMm = 0.5;  // PnP on a chessboard at 0.5 m, 0.2 px
};

/// Pairs from tool poses looking at a target fixed in the base: cMo = (bMt X)^-1 bMo.
/// manyAxes: the tool turned by 25..45 deg about random axes (the recording protocol of
/// docs/calibration.md); false: all about the tool's z axis.
std::vector<PosePair> syntheticPairs(int n, std::uint32_t seed, const Noise& noise,
                                     bool manyAxes = true) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Isometry3d bMo = pose({0.6, 0.0, 0.0}, Eigen::Matrix3d::Identity());
  const Eigen::Isometry3d x = trueX();
  std::vector<PosePair> pairs;
  std::normal_distribution<double> nt(0.0, 1.0);
  for (int i = 0; i < n; ++i) {
    Eigen::Matrix3d r;
    if (manyAxes) {
      const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
      r = Eigen::AngleAxisd((25 + 20 * std::abs(u(rng))) * kDeg, axis).toRotationMatrix();
    } else {
      r = Eigen::AngleAxisd(60 * kDeg * u(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    }
    const Eigen::Isometry3d bMt = pose({0.1 * u(rng), 0.1 * u(rng), 0.4 + 0.1 * u(rng)}, r);
    PosePair p;
    p.cMo = (bMt * x).inverse() * bMo;
    p.bMt = bMt;
    p.bMt.linear() = p.bMt.linear() * smallRotation(rng, noise.toolDeg * kDeg);
    p.bMt.translation() += 1e-3 * noise.toolMm * Eigen::Vector3d(nt(rng), nt(rng), nt(rng));
    p.cMo.linear() = smallRotation(rng, noise.cameraDeg * kDeg) * p.cMo.linear();
    p.cMo.translation() += 1e-3 * noise.cameraMm * Eigen::Vector3d(nt(rng), nt(rng), nt(rng));
    pairs.push_back(p);
  }
  return pairs;
}

double rotationErrorDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() / kDeg;
}

nlohmann::json poseJson(const Eigen::Isometry3d& m) {
  const Eigen::Quaterniond q(m.linear());
  return {{"translation", {m.translation().x(), m.translation().y(), m.translation().z()}},
          {"quaternion", {q.x(), q.y(), q.z(), q.w()}}};
}

void writeText(const QString& file, const std::string& text) {
  std::ofstream(file.toStdString()) << text;
}

}  // namespace

class TestHandEye : public QObject {
  Q_OBJECT

 private slots:
  void recoversKnownXWithNoise_data();
  void recoversKnownXWithNoise();
  void exactPairsHaveZeroResidual();
  void wrongXHasLargeResidual();
  void degenerateMotionsAreRefused();
  void tooFewPairsAreRefused();
  void pairsFileRoundTrip();
  void pairsFileErrorsNameTheField();
  void extrinsicsFileRoundTrip();
};

void TestHandEye::recoversKnownXWithNoise_data() {
  QTest::addColumn<QString>("method");
  QTest::newRow("park") << "park";
  QTest::newRow("tsai") << "tsai";
}

void TestHandEye::recoversKnownXWithNoise() {
  QFETCH(QString, method);
  calibration::HandEyeSettings s;
  s.method = calibration::handEyeMethod(method.toStdString());
  double worstRot = 0, worstMm = 0;
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    const auto r = calibration::solveHandEye(syntheticPairs(20, seed, Noise{}), s);
    const double rot = rotationErrorDeg(r.tMc, trueX());
    const double mm = 1e3 * (r.tMc.translation() - trueX().translation()).norm();
    qInfo(
        "%s seed %u: rotation error %.3f deg, translation error %.2f mm, residual %.3f deg / "
        "%.2f mm rms",
        qPrintable(method), seed, rot, mm, r.residual.rotationRmsDeg,
        1e3 * r.residual.translationRmsM);
    worstRot = std::max(worstRot, rot);
    worstMm = std::max(worstMm, mm);
    QCOMPARE(r.pairs, 20);
    QCOMPARE(r.residual.motions, 20 * 19 / 2);
  }
  QVERIFY2(worstRot < 0.5, qPrintable(QString::number(worstRot)));
  QVERIFY2(worstMm < 2.0, qPrintable(QString::number(worstMm)));
}

void TestHandEye::exactPairsHaveZeroResidual() {
  const auto pairs = syntheticPairs(8, 3, Noise{0, 0, 0, 0});
  const auto res = calibration::handEyeResidual(pairs, trueX());
  QVERIFY(res.rotationMaxDeg < 1e-6);
  QVERIFY(res.translationMaxM < 1e-9);
  const auto r = calibration::solveHandEye(pairs);
  QVERIFY(rotationErrorDeg(r.tMc, trueX()) < 1e-4);
  QVERIFY((r.tMc.translation() - trueX().translation()).norm() < 1e-6);
}

void TestHandEye::wrongXHasLargeResidual() {
  // Negative control of the residual: X off by 5 deg and 1 cm does not satisfy AX = XB.
  const auto pairs = syntheticPairs(8, 3, Noise{0, 0, 0, 0});
  Eigen::Isometry3d wrong = trueX();
  wrong.linear() = wrong.linear() * Eigen::AngleAxisd(5 * kDeg, Eigen::Vector3d::UnitY());
  wrong.translation() += Eigen::Vector3d(0.01, 0, 0);
  const auto res = calibration::handEyeResidual(pairs, wrong);
  QVERIFY2(res.rotationRmsDeg > 1.0, qPrintable(QString::number(res.rotationRmsDeg)));
  QVERIFY2(res.translationRmsM > 0.005, qPrintable(QString::number(res.translationRmsM)));
}

void TestHandEye::degenerateMotionsAreRefused() {
  const auto pairs = syntheticPairs(15, 2, Noise{}, /*manyAxes=*/false);
  try {
    calibration::solveHandEye(pairs);
    QFAIL("rotations about one axis were accepted");
  } catch (const calibration::HandEyeError& e) {
    qInfo("refused: %s", e.what());
    QVERIFY2(std::string(e.what()).find("degenerate motions") != std::string::npos, e.what());
  }
  // Pure translations: no rotation at all.
  auto still = syntheticPairs(6, 2, Noise{0, 0, 0, 0});
  for (auto& p : still) {
    const Eigen::Isometry3d x = trueX(), bMo = pose({0.6, 0, 0}, Eigen::Matrix3d::Identity());
    p.bMt.linear().setIdentity();
    p.cMo = (p.bMt * x).inverse() * bMo;
  }
  QVERIFY_THROWS_EXCEPTION(calibration::HandEyeError, calibration::solveHandEye(still));
}

void TestHandEye::tooFewPairsAreRefused() {
  QVERIFY_THROWS_EXCEPTION(calibration::HandEyeError,
                           calibration::solveHandEye(syntheticPairs(2, 1, Noise{})));
}

void TestHandEye::pairsFileRoundTrip() {
  QTemporaryDir dir;
  const auto pairs = syntheticPairs(12, 4, Noise{});
  nlohmann::json j;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    nlohmann::json p = {{"bMt", poseJson(pairs[i].bMt)}, {"cMo", poseJson(pairs[i].cMo)}};
    if (i == 0) {  // one pose as a 4 x 4 matrix
      nlohmann::json rows = nlohmann::json::array();
      for (int r = 0; r < 4; ++r)
        rows.push_back({pairs[i].bMt.matrix()(r, 0), pairs[i].bMt.matrix()(r, 1),
                        pairs[i].bMt.matrix()(r, 2), pairs[i].bMt.matrix()(r, 3)});
      p["bMt"] = {{"matrix", rows}};
    }
    j["pairs"].push_back(p);
  }
  writeText(dir.filePath("pairs.json"), j.dump(2));
  const auto loaded = calibration::loadPosePairs(dir.filePath("pairs.json").toStdString());
  QCOMPARE(loaded.size(), pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    QVERIFY((loaded[i].bMt.matrix() - pairs[i].bMt.matrix()).norm() < 1e-9);
    QVERIFY((loaded[i].cMo.matrix() - pairs[i].cMo.matrix()).norm() < 1e-9);
  }
}

void TestHandEye::pairsFileErrorsNameTheField() {
  QTemporaryDir dir;
  const auto file = dir.filePath("bad.json");
  const std::string good = poseJson(trueX()).dump();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{", "bad.json: not JSON"},
      {R"({"poses": []})", "bad.json: pairs: missing"},
      {R"({"pairs": [{"bMt": )" + good + R"(}]})", "pairs[0].cMo: missing"},
      {R"({"pairs": [{"bMt": )" + good +
           R"(, "cMo": {"translation": [0, 0], "quaternion": [0, 0, 0, 1]}}]})",
       "pairs[0].cMo.translation: expected an array of 3 numbers"},
      {R"({"pairs": [{"bMt": )" + good +
           R"(, "cMo": {"translation": [0, 0, 1], "quaternion": [0, 0, 0, 2]}}]})",
       "pairs[0].cMo.quaternion: not a unit quaternion"},
      {R"({"pairs": [{"bMt": {"matrix": [[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}, "cMo": )" +
           good + "}]}",
       "pairs[0].bMt.matrix: the rotation part is not a rotation"},
      {R"({"pairs": [{"bMt": )" + good +
           R"(, "cMo": {"translation": [0, "a", 1], "quaternion": [0, 0, 0, 1]}}]})",
       "pairs[0].cMo.translation[1]: expected a number"},
  };
  for (const auto& [text, expected] : cases) {
    writeText(file, text);
    try {
      calibration::loadPosePairs(file.toStdString());
      QFAIL(qPrintable(QString::fromStdString("accepted: " + text)));
    } catch (const calibration::CalibrationFileError& e) {
      QVERIFY2(std::string(e.what()).find(expected) != std::string::npos, e.what());
    }
  }
  QVERIFY_THROWS_EXCEPTION(calibration::CalibrationFileError,
                           calibration::loadPosePairs(dir.filePath("missing.json").toStdString()));
}

void TestHandEye::extrinsicsFileRoundTrip() {
  QTemporaryDir dir;
  const auto r = calibration::solveHandEye(syntheticPairs(15, 1, Noise{}));
  calibration::Extrinsics e;
  e.parentMchild = r.tMc;
  const auto file = dir.filePath("camera_to_tool.json").toStdString();
  calibration::writeExtrinsics(file, e, r);
  const auto back = calibration::loadExtrinsics(file);
  QCOMPARE(back.parentFrame, std::string("tool0"));
  QCOMPARE(back.childFrame, std::string("camera_link"));
  QVERIFY((back.parentMchild.matrix() - r.tMc.matrix()).norm() < 1e-8);
  QVERIFY(calibration::staticTransformCommand(back).find(
              "--frame-id tool0 --child-frame-id camera_link") != std::string::npos);
  writeText(dir.filePath("x.json"), R"({"format": "something-else", "transform": {}})");
  try {
    calibration::loadExtrinsics(dir.filePath("x.json").toStdString());
    QFAIL("a foreign file was accepted");
  } catch (const calibration::CalibrationFileError& err) {
    QVERIFY2(std::string(err.what()).find("x.json: format") != std::string::npos, err.what());
  }
}

QTEST_GUILESS_MAIN(TestHandEye)
#include "test_hand_eye.moc"
