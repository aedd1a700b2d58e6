#include "sim_devices.h"

namespace visnav::simosg {

SimCamera::SimCamera(std::shared_ptr<sim::Simulation> sim, std::shared_ptr<sim::RenderBackend> renderer,
                     hardware::CameraKind kind)
    : sim_(std::move(sim)), renderer_(std::move(renderer)), kind_(kind) {}

std::string SimCamera::name() const {
  return kind_ == hardware::CameraKind::Perspective ? "pantilt" : "omni";
}

hardware::Frame SimCamera::grab(hardware::Time t) {
  hardware::Frame f;
  f.stamp = t;
  f.sequence = ++sequence_;
  if (kind_ == hardware::CameraKind::Perspective) {
    f.image = renderer_->renderPerspective(sim_->perspectiveCameraPose(t), sim_->world().robot.perspective);
  } else {
    f.image = renderer_->renderOmni(sim_->omniViewpointPose(t), sim_->world().robot.omni);
  }
  return f;
}

}  // namespace visnav::simosg
