#include "visnav/servo/ibvs_controller.h"

#include <Eigen/Dense>
#include <cmath>

#include "visnav/servo/matched_pairs.h"

namespace visnav::servo {

IbvsController::IbvsController(const geometry::CameraIntrinsics& camera, IbvsSettings settings)
    : camera_(camera),
      settings_(settings),
      monitor_({settings.threshold, settings.threshold}, settings.consecutive) {}

std::string IbvsController::name() const {
  switch (settings_.depth) {
    case IbvsDepth::Desired:
      return "ibvs-desired-depth";
    case IbvsDepth::Current:
      return "ibvs-current-depth";
    case IbvsDepth::Mean:
      return "ibvs-mean-depth";
  }
  return "ibvs";
}

ServoOutput IbvsController::compute(const vision::FeatureSet& current,
                                    const vision::FeatureSet& reference,
                                    const std::vector<vision::FeatureMatch>& matches) {
  ServoOutput out;
  const auto pairs = matchedPairs(current, reference, matches, camera_);
  const int n = int(pairs.size());
  out.matches = n;
  if (n < settings_.minimumFeatures) {
    out.reason = "too few matched features: " + std::to_string(n) + " < " +
                 std::to_string(settings_.minimumFeatures);
    monitor_.update({}, false);
    return out;
  }
  // Normalised image coordinates x = u / fx, y = v / fy (eq. 2.16 with lambda = 1).
  Eigen::MatrixXd j(2 * n, 6);
  Eigen::VectorXd e(2 * n);
  double sx = 0, sy = 0;
  const double zStar = settings_.desiredDepth;
  for (int i = 0; i < n; ++i) {
    const double x = pairs.current[std::size_t(i)].x() / camera_.fx;
    const double y = pairs.current[std::size_t(i)].y() / camera_.fy;
    const double zCur =
        zStar * pairs.referenceSigma[std::size_t(i)] / pairs.currentSigma[std::size_t(i)];
    double z = zStar;
    if (settings_.depth == IbvsDepth::Current) z = zCur;
    if (settings_.depth == IbvsDepth::Mean) z = 0.5 * (zCur + zStar);
    // eq. 2.16 (camera-velocity form: a point moves opposite to the camera)
    j.row(2 * i) << -1 / z, 0, x / z, x * y, -(1 + x * x), y;
    j.row(2 * i + 1) << 0, -1 / z, y / z, 1 + y * y, -x * y, -x;
    e(2 * i) = x - pairs.reference[std::size_t(i)].x() / camera_.fx;
    e(2 * i + 1) = y - pairs.reference[std::size_t(i)].y() / camera_.fy;
    sx += e(2 * i) * e(2 * i);
    sy += e(2 * i + 1) * e(2 * i + 1);
  }
  out.featureErrors = {std::sqrt(sx / n), std::sqrt(sy / n)};
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(j);
  if (cod.rank() < 6) {
    out.reason = "interaction matrix rank " + std::to_string(cod.rank()) + " < 6";
    monitor_.update({}, false);
    return out;
  }
  Eigen::VectorXd r = -settings_.gain * cod.solve(e);  // eq. 2.15
  if (settings_.trustRegion) {
    // eq. 2.18: limit the predicted pixel step of one iteration to a_k
    const Eigen::VectorXd step = j * r * settings_.dt;
    double lk = 0;
    for (int i = 0; i < n; ++i)
      lk = std::max(lk, std::hypot(step(2 * i) * camera_.fx, step(2 * i + 1) * camera_.fy));
    if (lk > 0) r *= std::min(1.0, settings_.maxPixelStep / lk);
  }
  CameraTwist t;
  t.v = r.head<3>();
  t.w = r.tail<3>();
  out.twist = saturate(t, settings_.limits);
  out.state = monitor_.update(out.featureErrors) ? ServoState::Converged : ServoState::Servoing;
  return out;
}

}  // namespace visnav::servo
