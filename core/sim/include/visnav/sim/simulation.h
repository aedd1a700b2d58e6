#pragma once
// The simulated robot in its world: differential-drive kinematics with wheel limits, noisy
// odometry, pan-tilt head, collisions, and the cameras' poses. Time advances lazily: every
// device call names the clock time it is for, and the simulation integrates up to it in fixed
// sub-steps, so a lock-step run gives the same numbers every time. Thread-safe.

#include <memory>
#include <mutex>
#include <random>

#include "visnav/hardware/clock.h"
#include "visnav/hardware/devices.h"
#include "visnav/sim/collision_map.h"
#include "visnav/sim/diff_drive.h"
#include "visnav/sim/simulator_oracle.h"
#include "visnav/sim/world.h"

namespace visnav::sim {

class RenderBackend;

class Simulation {
 public:
  /// seed drives every random number (odometry noise).
  Simulation(World world, std::uint64_t seed);
  ~Simulation();

  const World& world() const { return world_; }

  /// Integrate the state up to time t (no-op when t is not later than the current time).
  void advanceTo(hardware::Time t);

  // Mobile base.
  void setTwist(const geometry::Twist2D& cmd, hardware::Time t);
  hardware::Odometry readOdometry(hardware::Time t);
  hardware::BaseLimits baseLimits() const;

  // Pan-tilt head.
  void setPanTiltRates(double panRate, double tiltRate, hardware::Time t);
  hardware::PanTiltState readPanTilt(hardware::Time t);
  hardware::PanTiltLimits panTiltLimits() const;

  /// Camera poses at time t (OpenCV camera frame for the perspective camera; the omni
  /// viewpoint frame with y up and z along the robot's heading).
  Eigen::Isometry3d perspectiveCameraPose(hardware::Time t);
  Eigen::Isometry3d omniViewpointPose(hardware::Time t);

  /// The renderer for the cameras and the 3D view, or nullptr (kinematics-only simulation).
  void setRenderer(std::shared_ptr<RenderBackend> renderer);
  std::shared_ptr<RenderBackend> renderer() const;

  /// Ground truth, for tests, benchmarks and the sim-only status readout.
  const SimulatorOracle& oracle() const { return oracle_; }

 private:
  friend class SimulatorOracle;
  void stepLocked(double dt);

  World world_;
  CollisionMap collisions_;
  mutable std::mutex mutex_;
  std::mt19937_64 rng_;
  DiffDriveModel drive_;
  geometry::RobotPose truePose_;
  geometry::RobotPose odomPose_;
  geometry::Twist2D commanded_;
  bool collision_ = false;
  std::uint64_t collisionCount_ = 0;
  double distanceDriven_ = 0.0;
  double pan_ = 0.0, tilt_ = 0.0, panRate_ = 0.0, tiltRate_ = 0.0;
  hardware::Time now_{0};
  std::shared_ptr<RenderBackend> renderer_;
  SimulatorOracle oracle_;
};

}  // namespace visnav::sim
