#include "visnav/calibration/hand_eye.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <opencv2/calib3d.hpp>
#include <sstream>

namespace visnav::calibration {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string fmt(double v, int digits = 2) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

cv::Mat toCv(const Eigen::Matrix3d& r) {
  cv::Mat m(3, 3, CV_64F);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.at<double>(i, j) = r(i, j);
  return m;
}

cv::Mat toCv(const Eigen::Vector3d& t) {
  return (cv::Mat_<double>(3, 1) << t.x(), t.y(), t.z());
}

cv::HandEyeCalibrationMethod cvMethod(HandEyeMethod m) {
  switch (m) {
    case HandEyeMethod::Tsai:
      return cv::CALIB_HAND_EYE_TSAI;
    case HandEyeMethod::Park:
      return cv::CALIB_HAND_EYE_PARK;
    case HandEyeMethod::Horaud:
      return cv::CALIB_HAND_EYE_HORAUD;
    case HandEyeMethod::Andreff:
      return cv::CALIB_HAND_EYE_ANDREFF;
    case HandEyeMethod::Daniilidis:
      return cv::CALIB_HAND_EYE_DANIILIDIS;
  }
  return cv::CALIB_HAND_EYE_PARK;
}

}  // namespace

HandEyeMethod handEyeMethod(const std::string& n) {
  if (n == "tsai") return HandEyeMethod::Tsai;
  if (n == "park") return HandEyeMethod::Park;
  if (n == "horaud") return HandEyeMethod::Horaud;
  if (n == "andreff") return HandEyeMethod::Andreff;
  if (n == "daniilidis") return HandEyeMethod::Daniilidis;
  throw HandEyeError("unknown hand-eye method '" + n +
                     "' (known: tsai, park, horaud, andreff, daniilidis)");
}

std::string name(HandEyeMethod m) {
  switch (m) {
    case HandEyeMethod::Tsai:
      return "tsai";
    case HandEyeMethod::Park:
      return "park";
    case HandEyeMethod::Horaud:
      return "horaud";
    case HandEyeMethod::Andreff:
      return "andreff";
    case HandEyeMethod::Daniilidis:
      return "daniilidis";
  }
  return "?";
}

HandEyeResidual handEyeResidual(const std::vector<PosePair>& pairs, const Eigen::Isometry3d& x) {
  HandEyeResidual r;
  double sr = 0, st = 0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    for (std::size_t j = i + 1; j < pairs.size(); ++j) {
      const Eigen::Isometry3d a = pairs[i].bMt.inverse() * pairs[j].bMt;  // tool motion
      const Eigen::Isometry3d b = pairs[i].cMo * pairs[j].cMo.inverse();  // camera motion
      const Eigen::Isometry3d e = (a * x).inverse() * (x * b);            // A X = X B
      const double angle = Eigen::AngleAxisd(e.linear()).angle() / kDeg;
      const double t = e.translation().norm();
      sr += angle * angle;
      st += t * t;
      r.rotationMaxDeg = std::max(r.rotationMaxDeg, angle);
      r.translationMaxM = std::max(r.translationMaxM, t);
      ++r.motions;
    }
  }
  if (r.motions) {
    r.rotationRmsDeg = std::sqrt(sr / r.motions);
    r.translationRmsM = std::sqrt(st / r.motions);
  }
  return r;
}

HandEyeResult solveHandEye(const std::vector<PosePair>& pairs, const HandEyeSettings& s) {
  if (pairs.size() < 3)
    throw HandEyeError("hand-eye: " + std::to_string(pairs.size()) +
                       " pose pairs; at least 3 are needed (10 or more recommended)");
  // The motions' rotation axes (of A, in the tool frame): all about one axis, X's translation
  // along that axis is unobservable (Tsai and Lenz 1989) and the solvers return garbage.
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  int motions = 0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    for (std::size_t j = i + 1; j < pairs.size(); ++j) {
      const Eigen::AngleAxisd aa((pairs[i].bMt.inverse() * pairs[j].bMt).linear());
      if (aa.angle() < s.minRotationDeg * kDeg) continue;
      scatter += aa.axis() * aa.axis().transpose();
      ++motions;
    }
  }
  if (motions < 2)
    throw HandEyeError("hand-eye: the tool rotates by less than " + fmt(s.minRotationDeg, 0) +
                       " deg between the poses; rotate it between the recordings");
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  const double spread = eig.eigenvalues()(1) / eig.eigenvalues()(2);
  if (spread < s.minAxisSpread)
    throw HandEyeError(
        "hand-eye: degenerate motions: every tool rotation is about (nearly) one axis (axis "
        "spread " +
        fmt(spread, 4) + ", need " + fmt(s.minAxisSpread, 3) +
        "); the camera's offset along that axis cannot be observed. Record poses rotated about "
        "at least two non-parallel axes (e.g. tilt the tool as well as turning it)");

  std::vector<cv::Mat> rG2B, tG2B, rT2C, tT2C;
  for (const auto& p : pairs) {
    rG2B.push_back(toCv(Eigen::Matrix3d(p.bMt.linear())));
    tG2B.push_back(toCv(Eigen::Vector3d(p.bMt.translation())));
    rT2C.push_back(toCv(Eigen::Matrix3d(p.cMo.linear())));
    tT2C.push_back(toCv(Eigen::Vector3d(p.cMo.translation())));
  }
  cv::Mat r, t;
  cv::calibrateHandEye(rG2B, tG2B, rT2C, tT2C, r, t, cvMethod(s.method));
  HandEyeResult out;
  Eigen::Matrix3d rot;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rot(i, j) = r.at<double>(i, j);
  // Re-orthonormalise (the solvers' output is orthonormal to rounding only).
  out.tMc.linear() = Eigen::Quaterniond(rot).normalized().toRotationMatrix();
  out.tMc.translation() = Eigen::Vector3d(t.at<double>(0), t.at<double>(1), t.at<double>(2));
  if (!out.tMc.matrix().allFinite())
    throw HandEyeError("hand-eye: the solver returned a non-finite transform");
  out.method = s.method;
  out.pairs = int(pairs.size());
  out.axisSpread = spread;
  out.residual = handEyeResidual(pairs, out.tMc);
  return out;
}

}  // namespace visnav::calibration
