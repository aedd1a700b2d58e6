#pragma once
// The simulated robot's devices: thin adapters from core/hardware interfaces onto one
// core/sim Simulation and the render service.

#include <memory>

#include "visnav/hardware/devices.h"
#include "visnav/sim/render_backend.h"
#include "visnav/sim/simulation.h"

namespace visnav::simosg {

class SimMobileBase final : public hardware::MobileBase {
 public:
  explicit SimMobileBase(std::shared_ptr<sim::Simulation> sim) : sim_(std::move(sim)) {}
  std::string name() const override { return "base"; }
  void setTwist(const geometry::Twist2D& cmd, hardware::Time t) override { sim_->setTwist(cmd, t); }
  hardware::Odometry readOdometry(hardware::Time t) override { return sim_->readOdometry(t); }
  hardware::BaseLimits limits() const override { return sim_->baseLimits(); }

 private:
  std::shared_ptr<sim::Simulation> sim_;
};

class SimPanTilt final : public hardware::PanTilt {
 public:
  explicit SimPanTilt(std::shared_ptr<sim::Simulation> sim) : sim_(std::move(sim)) {}
  std::string name() const override { return "pantilt-head"; }
  void setRates(double pan, double tilt, hardware::Time t) override { sim_->setPanTiltRates(pan, tilt, t); }
  hardware::PanTiltState read(hardware::Time t) override { return sim_->readPanTilt(t); }
  hardware::PanTiltLimits limits() const override { return sim_->panTiltLimits(); }

 private:
  std::shared_ptr<sim::Simulation> sim_;
};

/// The pan-tilt camera ("pantilt") or the omni camera ("omni"), rendered at the pose the
/// simulation has at the requested time.
class SimCamera final : public hardware::Camera {
 public:
  SimCamera(std::shared_ptr<sim::Simulation> sim, std::shared_ptr<sim::RenderBackend> renderer,
            hardware::CameraKind kind);
  std::string name() const override;
  hardware::CameraKind kind() const override { return kind_; }
  geometry::CameraIntrinsics intrinsics() const override { return sim_->world().robot.perspective; }
  geometry::ParabolicOmniModel omniModel() const override { return sim_->world().robot.omni; }
  hardware::Frame grab(hardware::Time t) override;

 private:
  std::shared_ptr<sim::Simulation> sim_;
  std::shared_ptr<sim::RenderBackend> renderer_;
  hardware::CameraKind kind_;
  std::uint64_t sequence_ = 0;
};

}  // namespace visnav::simosg
