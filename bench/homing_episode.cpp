#include "homing_episode.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "visnav/geometry/planar_transform.h"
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

// Two side walls at x = +-1 m (textured from the floor to 2.2 m, z -2..8) and an end wall at
// z = 8 m, their normals towards the corridor; ids renumbered across the walls.
sim::FeatureScene corridorScene(int perWall, std::uint64_t seed) {
  sim::FeatureScene scene;
  const auto add = [&](const Eigen::Isometry3d& wMo, double w, double h, std::uint64_t s) {
    for (auto f : sim::texturedPoster(w, h, perWall, s, wMo).features) {
      f.id = int(scene.features.size());
      scene.features.push_back(f);
    }
  };
  for (double side : {1.0, -1.0}) {
    Eigen::Isometry3d wMo = Eigen::Isometry3d::Identity();
    wMo.translate(Eigen::Vector3d(side, 1.1, 3.0));
    wMo.rotate(Eigen::AngleAxisd(side * M_PI / 2, Eigen::Vector3d::UnitY()));  // normal -x side
    add(wMo, 10.0, 2.2, seed * 3 + (side > 0 ? 1 : 2));
  }
  Eigen::Isometry3d end = Eigen::Isometry3d::Identity();
  end.translate(Eigen::Vector3d(0.0, 1.1, 8.0));
  add(end, 2.0, 2.2, seed * 3 + 3);
  scene.centre = end.translation();
  return scene;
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
  auto scene = spec.corridor ? corridorScene(spec.corridorFeaturesPerWall, spec.seed)
                             : sim::texturedPoster(1.2, 0.9, spec.posterFeatures, spec.seed, wMo);
  if (spec.corridor) wMo.translation() = scene.centre;
  sim::ProjectedFeatureCamera camera(
      k, std::move(scene), sim::FeatureNoise{spec.pixelNoise, 1.0, 0.01}, spec.seed * 7919 + 1);

  const double refTilt = spec.corridor  ? 0.0
                         : spec.ceiling ? std::atan2(1.5, 0.5)
                                        : std::atan2(0.25, spec.posterDistance);
  auto refView = camera.view(panTiltCameraPose(goal, 0.0, refTilt));
  auto refSet = std::make_shared<vision::FeatureSet>(refView.features);

  navigation::VisualHomingSettings hs;
  hs.camera = k;
  hs.virtualPlane = spec.virtualPlane;
  hs.compensateAge = spec.compensateAge;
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
  struct Seen {
    sim::ProjectedView view;
    double yaw, pan, tilt, time;
  };
  std::optional<Seen> seen, pending;
  const int steps = int(spec.maxTime / spec.dt);
  for (int i = 0; i < steps; ++i) {
    const double t = i * spec.dt;
    auto view = camera.view(panTiltCameraPose(pose, pan, tilt));
    // The image of the previous feature period, with the state it was taken in.
    const int every = std::max(1, spec.featureEverySteps);
    if (i % every == 0) {
      seen = pending.value_or(Seen{view, pose.theta, pan, tilt, t});
      pending = Seen{view, pose.theta, pan, tilt, t};
    }
    if (every > 1) view = seen->view;
    auto fp = std::make_shared<vision::FeatureProducts>();
    fp->time = every > 1 ? seen->time : t;
    if (every > 1 && spec.stampFeatures) {
      fp->robotYaw = seen->yaw;
      fp->pan = seen->pan;
      fp->tilt = seen->tilt;
    }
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
  const auto residual = geometry::relativePose(goal, pose);
  r.lateralError = std::abs(residual.x);
  r.longitudinalError = std::abs(residual.z);
  r.headingErrorDeg = std::abs(residual.theta) * 180.0 / M_PI;
  return r;
}

}  // namespace visnav::bench
