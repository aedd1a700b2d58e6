#include "homing_episode.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <memory>

#include "visnav/geometry/robot_pose.h"
#include "visnav/navigation/homing_moments_controller.h"
#include "visnav/navigation/homing_polar_controller.h"
#include "visnav/sim/diff_drive.h"
#include "visnav/sim/projected_feature_camera.h"
#include "visnav/vision/perception_pipeline.h"

namespace visnav::bench {

namespace {

constexpr double kPanTiltHeight = 1.1, kPanTiltForward = 0.1;  // docs/frames.md

}  // namespace

Eigen::Isometry3d panTiltCameraPose(const geometry::RobotPose& r, double pan, double tilt) {
  Eigen::Isometry3d rMp = Eigen::Isometry3d::Identity();
  rMp.translate(Eigen::Vector3d(0, kPanTiltHeight, kPanTiltForward));
  rMp.rotate(Eigen::AngleAxisd(pan, Eigen::Vector3d::UnitY()));
  rMp.rotate(Eigen::AngleAxisd(-tilt, Eigen::Vector3d::UnitX()));
  Eigen::Isometry3d pMc = Eigen::Isometry3d::Identity();
  pMc.rotate(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()));
  return geometry::toIsometry(r) * rMp * pMc;
}

namespace {

std::unique_ptr<navigation::HomingControl> makeControl(const HomingEpisodeSpec& s) {
  if (s.controller == navigation::HomingController::Moments)
    return std::make_unique<navigation::MomentsHomingController>(s.moments);
  if (s.controller == navigation::HomingController::Polar)
    return std::make_unique<navigation::PolarHomingController>(s.polar);
  if (s.controller == navigation::HomingController::Jacobian)
    return std::make_unique<navigation::JacobianHomingControl>(s.jacobian);
  return navigation::makeHomingControl(s.controller);
}

}  // namespace

HomingEpisodeResult runHomingEpisode(const HomingEpisodeSpec& spec) {
  geometry::CameraIntrinsics k;  // 640x480, f = 525 px
  // The goal: robot at the origin looking along +z; the poster on a wall ahead, its centre
  // 0.25 m above the camera.
  const geometry::RobotPose goal{0.0, 0.0, 0.0};
  const double posterZ = kPanTiltForward + spec.posterDistance;
  Eigen::Isometry3d wMo = Eigen::Isometry3d::Identity();
  if (spec.ceiling) {
    // Facing down (-z of O along -y of W), 0.5 m ahead of the goal's pan-tilt point.
    wMo.translate(Eigen::Vector3d(0.0, kPanTiltHeight + 1.5, kPanTiltForward + 0.5));
    wMo.rotate(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()));
  } else {
    wMo.translate(Eigen::Vector3d(0.0, kPanTiltHeight + 0.25, posterZ));
  }
  sim::ProjectedFeatureCamera camera(
      k, sim::texturedPoster(1.2, 0.9, spec.posterFeatures, spec.seed, wMo),
      sim::FeatureNoise{spec.pixelNoise, 1.0, 0.01}, spec.seed * 7919 + 1);

  const double refTilt =
      spec.ceiling ? std::atan2(1.5, 0.5) : std::atan2(0.25, spec.posterDistance);
  auto refView = camera.view(panTiltCameraPose(goal, 0.0, refTilt));
  auto refSet = std::make_shared<vision::FeatureSet>(refView.features);

  navigation::VisualHomingSettings hs;
  hs.camera = k;
  hs.virtualPlane = spec.virtualPlane;
  hs.dt = spec.dt;
  navigation::VisualHoming homing(makeControl(spec), hs);
  homing.setReferences({navigation::HomingReference{refSet, 0.0, refTilt, nullptr, "goal"}});

  // Start: offset in the goal frame (x left, z forward), heading relative to the goal's.
  geometry::RobotPose pose{goal.x + spec.lateral, goal.z + spec.longitudinal,
                           goal.theta + spec.heading};
  // The pan-tilt starts on the poster (the thesis takes the initial angle from the omni view).
  const Eigen::Vector3d rel = wMo.translation() - panTiltCameraPose(pose, 0, 0).translation();
  double pan = geometry::wrapAngle(std::atan2(rel.x(), rel.z()) - pose.theta);
  double tilt = std::atan2(rel.y(), std::hypot(rel.x(), rel.z()));

  sim::DiffDriveModel drive;
  HomingEpisodeResult r;
  const int steps = int(spec.maxTime / spec.dt);
  for (int i = 0; i < steps; ++i) {
    const double t = i * spec.dt;
    auto view = camera.view(panTiltCameraPose(pose, pan, tilt));
    auto fp = std::make_shared<vision::FeatureProducts>();
    fp->time = t;
    fp->features = view.features;
    fp->reference = refSet;
    fp->matches = sim::matchByIdentity(view, refView);
    if (spec.loseMatches) spec.loseMatches(i, fp->matches);
    auto frame = std::make_shared<vision::PerceptionFrame>();
    frame->time = t;
    frame->features = fp;
    // Centroid of the matched reference features in the current image (what gaze keeps centred).
    if (!fp->matches.empty()) {
      double u = 0, v = 0;
      for (const auto& m : fp->matches) {
        u += view.features.features[std::size_t(m.query)].u;
        v += view.features.features[std::size_t(m.query)].v;
      }
      u /= double(fp->matches.size());
      v /= double(fp->matches.size());
      r.maxCentroidOffset = std::max(
          {r.maxCentroidOffset, std::abs(u - k.cx) / k.width, std::abs(v - k.cy) / k.height});
    }
    navigation::BehaviourInput in;
    in.time = t;
    in.odometry = pose;
    in.velocity = drive.twist();
    in.pan = pan;
    in.tilt = tilt;
    in.perception = frame;
    const auto out = homing.step(in);
    r.reason = out.reason;
    r.steps.push_back({i, int(fp->matches.size()), out.twist, pose, out.reason});
    if (spec.trace)
      std::fprintf(stderr, "t %.1f pose %.3f %.3f %.1f pan %.1f tilt %.1f v %.3f w %.3f | %s\n", t,
                   pose.x, pose.z, pose.theta * 180 / M_PI, pan * 180 / M_PI, tilt * 180 / M_PI,
                   out.twist.v, out.twist.omega, out.reason.c_str());
    if (!std::isfinite(out.twist.v) || !std::isfinite(out.twist.omega)) r.finite = false;
    if (out.reason.find("holds") != std::string::npos) ++r.holds;
    r.omegaTail.push_back(out.twist.omega);
    if (r.omegaTail.size() > 50) r.omegaTail.erase(r.omegaTail.begin());
    if (out.progress == navigation::BehaviourProgress::Done) {
      r.done = true;
      r.time = t;
      break;
    }
    const auto twist = drive.update(out.twist, spec.dt);
    pose = sim::DiffDriveModel::integrate(pose, twist, spec.dt);
    if (out.gaze) {
      pan += out.gaze->pan * spec.dt;
      tilt += out.gaze->tilt * spec.dt;
    }
    r.time = t + spec.dt;
  }
  // Residual in the goal frame: x left across, z along the goal heading.
  const double dx = pose.x - goal.x, dz = pose.z - goal.z;
  const double c = std::cos(goal.theta), s = std::sin(goal.theta);
  r.lateralError = std::abs(c * dx - s * dz);
  r.longitudinalError = std::abs(s * dx + c * dz);
  r.headingErrorDeg = std::abs(geometry::wrapAngle(pose.theta - goal.theta)) * 180.0 / M_PI;
  return r;
}

}  // namespace visnav::bench
