#include "visnav/servo/moments_controller.h"

#include <Eigen/Geometry>

namespace visnav::servo {

MomentsController::MomentsController(const geometry::CameraIntrinsics& camera,
                                     MomentsControllerSettings settings)
    : camera_(camera),
      settings_(settings),
      monitor_(std::vector<double>(settings.thresholds.begin(), settings.thresholds.end()),
               settings.consecutive) {
  settings_.moments.focal = 0.5 * (camera.fx + camera.fy);
}

void MomentsController::reset() {
  monitor_.reset();
  previous_.reset();
  last_ = {};
}

std::string MomentsController::name() const {
  return settings_.moments.dofs == MomentDofs::Six ? "moments" : "moments-4dof";
}

std::vector<std::string> MomentsController::errorNames() const {
  return {"e_x", "e_y", "e_z", "e_alpha", "e_beta", "e_gamma"};
}

ServoOutput MomentsController::compute(const vision::FeatureSet& current,
                                       const vision::FeatureSet& reference,
                                       const std::vector<vision::FeatureMatch>& matches) {
  ServoOutput out;
  const auto pairs = matchedPairs(current, reference, matches, camera_);
  last_ = momentErrors(pairs, settings_.moments);
  out.matches = last_.matches;
  if (!last_.valid) {
    out.state = ServoState::HoldingStill;
    out.reason = last_.reason;
    monitor_.update({}, false);
    previous_.reset();
    return out;
  }
  const DofArray& e = last_.e;
  out.featureErrors.assign(e.begin(), e.end());
  // eq. 5.23, one PD law per DOF; the D part from the backward difference of the errors
  DofArray u{};
  const auto& g = settings_.gains;
  for (int i = 0; i < 6; ++i) {
    const double de = previous_ ? (e[i] - (*previous_)[i]) / settings_.dt : 0.0;
    u[i] = -(g.kp[i] * e[i] + g.kd[i] * de);
  }
  if (settings_.moments.dofs == MomentDofs::Four) u[kAlpha] = u[kBeta] = 0.0;
  previous_ = e;
  // The x, y, alpha, beta moments respond in the roll-compensated frame V; the camera frame is
  // V rolled by Delta f_gamma, so a vector in V is rotated by -Delta f_gamma into C.
  const double back = settings_.rollCompensatedTwist ? -last_.deltaFGamma : 0.0;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(back, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  CameraTwist t;
  t.v = r * Eigen::Vector3d(u[kX], u[kY], u[kZ]);
  t.w = r * Eigen::Vector3d(u[kAlpha], u[kBeta], u[kGamma]);
  out.twist = saturate(t, settings_.limits);
  // Not converged while a DOF is unobserved (servoWithoutTilt): the count starts again.
  out.state = monitor_.update(out.featureErrors, last_.tiltObservable) ? ServoState::Converged
                                                                       : ServoState::Servoing;
  if (!last_.tiltObservable) out.reason = last_.reason + ": servoing without the tilts";
  if (last_.centroidDegenerate)
    out.reason = "centroid weights degenerate: conventional centroid used";
  return out;
}

}  // namespace visnav::servo
