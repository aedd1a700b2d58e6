#include "visnav/sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "visnav/sim/render_backend.h"

namespace visnav::sim {

using geometry::RobotPose;
using geometry::Twist2D;
using hardware::Time;

namespace {
constexpr Time kSubStep = std::chrono::milliseconds(1);

WheelLimits wheelLimits(const RobotConfig& r) {
  return {r.wheelBase, r.maxWheelSpeed, r.maxWheelAccel};
}
}  // namespace

Simulation::Simulation(World world, std::uint64_t seed)
    : world_(std::move(world)),
      collisions_(world_),
      rng_(seed),
      drive_(wheelLimits(world_.robot)),
      truePose_(world_.robot.start),
      odomPose_(world_.robot.start),
      oracle_(*this) {}

Simulation::~Simulation() = default;

void Simulation::advanceTo(Time t) {
  std::lock_guard lock(mutex_);
  while (now_ < t) {
    const Time dt = std::min(kSubStep, t - now_);
    stepLocked(hardware::toSeconds(dt));
    now_ += dt;
  }
}

void Simulation::stepLocked(double dt) {
  const Twist2D twist = drive_.update(commanded_, dt);
  const RobotPose next = DiffDriveModel::integrate(truePose_, twist, dt);
  const bool moving = std::abs(twist.v) > 0.0 || std::abs(twist.omega) > 0.0;
  if (moving && collisions_.collides({next.x, next.z}, world_.robot.radius)) {
    // Blocked: the robot stops at its last free pose, the wheels stop, the bumper reports it.
    if (!collision_) ++collisionCount_;
    collision_ = true;
    drive_.halt();
  } else {
    // The bumper clears once the robot moves away from what it hit, not while it creeps on.
    if (collision_ && moving &&
        collisions_.clearance({next.x, next.z}) > collisions_.clearance({truePose_.x, truePose_.z}))
      collision_ = false;
    const double ds = twist.v * dt;
    const double dth = twist.omega * dt;
    distanceDriven_ += std::abs(ds);
    truePose_ = next;
    // Odometry: the wheel motion with random-walk errors whose variance grows linearly with
    // the distance travelled and the angle turned (docs/world-format.md, odometry_noise).
    const auto& n = world_.robot.odometryNoise;
    std::normal_distribution<double> gauss(0.0, 1.0);
    const double dsOdo = ds + n.translationStdPerMetre * std::sqrt(std::abs(ds)) * gauss(rng_);
    const double dthOdo = dth + n.rotationStdPerRadian * std::sqrt(std::abs(dth)) * gauss(rng_) +
                          n.rotationStdPerMetre * std::sqrt(std::abs(ds)) * gauss(rng_);
    odomPose_ = DiffDriveModel::integrate(odomPose_, {dsOdo / dt, dthOdo / dt}, dt);
  }
  const auto& r = world_.robot;
  pan_ = std::clamp(pan_ + panRate_ * dt, r.minPan, r.maxPan);
  tilt_ = std::clamp(tilt_ + tiltRate_ * dt, r.minTilt, r.maxTilt);
}

void Simulation::setTwist(const Twist2D& cmd, Time t) {
  advanceTo(t);
  std::lock_guard lock(mutex_);
  commanded_ = cmd;
}

hardware::Odometry Simulation::readOdometry(Time t) {
  advanceTo(t);
  std::lock_guard lock(mutex_);
  return {now_, odomPose_, drive_.twist(), collision_};
}

hardware::BaseLimits Simulation::baseLimits() const {
  const auto& r = world_.robot;
  const double maxOmega = 2.0 * r.maxWheelSpeed / r.wheelBase;
  return {r.maxWheelSpeed, maxOmega, r.maxWheelSpeed, r.maxWheelAccel, r.wheelBase};
}

void Simulation::setPanTiltRates(double panRate, double tiltRate, Time t) {
  advanceTo(t);
  std::lock_guard lock(mutex_);
  const auto& r = world_.robot;
  panRate_ = std::clamp(panRate, -r.maxPanRate, r.maxPanRate);
  tiltRate_ = std::clamp(tiltRate, -r.maxTiltRate, r.maxTiltRate);
}

hardware::PanTiltState Simulation::readPanTilt(Time t) {
  advanceTo(t);
  std::lock_guard lock(mutex_);
  return {now_, pan_, tilt_};
}

hardware::PanTiltLimits Simulation::panTiltLimits() const {
  const auto& r = world_.robot;
  return {r.minPan, r.maxPan, r.minTilt, r.maxTilt, r.maxPanRate, r.maxTiltRate};
}

Eigen::Isometry3d Simulation::perspectiveCameraPose(Time t) {
  advanceTo(t);
  std::lock_guard lock(mutex_);
  const auto& r = world_.robot;
  // wMc = wMr * rMp(pan, tilt) * pMc (docs/frames.md). Tilt up turns P's z towards +y, which
  // is a negative rotation about P's x (x points left).
  Eigen::Isometry3d rMp = Eigen::Isometry3d::Identity();
  rMp.translate(Eigen::Vector3d(0.0, r.panTiltHeight, r.panTiltForward));
  rMp.rotate(Eigen::AngleAxisd(pan_, Eigen::Vector3d::UnitY()));
  rMp.rotate(Eigen::AngleAxisd(-tilt_, Eigen::Vector3d::UnitX()));
  const Eigen::Isometry3d pMc(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()));
  return geometry::toIsometry(truePose_) * rMp * pMc;
}

Eigen::Isometry3d Simulation::omniViewpointPose(Time t) {
  advanceTo(t);
  std::lock_guard lock(mutex_);
  Eigen::Isometry3d m = geometry::toIsometry(truePose_);
  m.translate(Eigen::Vector3d(0.0, world_.robot.omniHeight, 0.0));
  return m;
}

void Simulation::setRenderer(std::shared_ptr<RenderBackend> renderer) {
  std::lock_guard lock(mutex_);
  renderer_ = std::move(renderer);
}

std::shared_ptr<RenderBackend> Simulation::renderer() const {
  std::lock_guard lock(mutex_);
  return renderer_;
}

GroundTruth SimulatorOracle::groundTruth() const {
  std::lock_guard lock(sim_.mutex_);
  GroundTruth g;
  g.pose = sim_.truePose_;
  g.twist = sim_.drive_.twist();
  g.distanceDriven = sim_.distanceDriven_;
  g.inCollision = sim_.collision_;
  g.collisions = sim_.collisionCount_;
  g.pan = sim_.pan_;
  g.tilt = sim_.tilt_;
  return g;
}

}  // namespace visnav::sim
