#include "sim_devices.h"

namespace visnav::simosg {

SimCamera::SimCamera(std::shared_ptr<sim::Simulation> sim,
                     std::shared_ptr<sim::RenderBackend> renderer, hardware::CameraKind kind)
    : sim_(std::move(sim)), renderer_(std::move(renderer)), kind_(kind) {}

std::string SimCamera::name() const {
  return kind_ == hardware::CameraKind::Perspective ? "pantilt" : "omni";
}

hardware::Frame SimCamera::grab(hardware::Time t) {
  hardware::Frame f;
  f.stamp = t;
  f.sequence = ++sequence_;
  // The operator's 3D view draws the robot and the pan-tilt frustum where they truly are;
  // updating them here costs two short render-thread jobs, no extra render.
  if (kind_ == hardware::CameraKind::Perspective) {
    const Eigen::Isometry3d wMc = sim_->perspectiveCameraPose(t);
    const geometry::CameraIntrinsics& k = sim_->world().robot.perspective;
    renderer_->setRobotPose(sim_->oracle().groundTruth().pose);
    renderer_->setPanTiltCameraPose(wMc, k);
    f.image = renderer_->renderPerspective(wMc, k);
  } else {
    const Eigen::Isometry3d wMo = sim_->omniViewpointPose(t);
    renderer_->setRobotPose(sim_->oracle().groundTruth().pose);
    f.image = renderer_->renderOmni(wMo, sim_->world().robot.omni);
  }
  return f;
}

}  // namespace visnav::simosg
