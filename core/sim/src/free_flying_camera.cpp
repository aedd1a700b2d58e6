#include "visnav/sim/free_flying_camera.h"

#include <cmath>

namespace visnav::sim {

namespace {
Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return m;
}
}  // namespace

void FreeFlyingCamera::apply(const Eigen::Vector3d& v, const Eigen::Vector3d& w, double dt) {
  if (!v.allFinite() || !w.allFinite() || !(dt > 0)) return;
  const Eigen::Vector3d phi = w * dt;
  const double th = phi.norm();
  const Eigen::Matrix3d k = hat(phi);
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity(), vm = Eigen::Matrix3d::Identity();
  if (th > 1e-9) {
    r = Eigen::AngleAxisd(th, phi / th).toRotationMatrix();
    vm += (1 - std::cos(th)) / (th * th) * k + (th - std::sin(th)) / (th * th * th) * k * k;
  } else {
    r += k;
    vm += 0.5 * k;
  }
  Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
  step.linear() = r;
  step.translation() = vm * (v * dt);
  wMc_ = wMc_ * step;
  // keep the rotation orthonormal over thousands of steps
  wMc_.linear() = Eigen::Quaterniond(wMc_.linear()).normalized().toRotationMatrix();
}

TaskSpaceError taskSpaceError(const Eigen::Isometry3d& wMcd, const Eigen::Isometry3d& wMc) {
  const Eigen::Isometry3d dMc = wMcd.inverse() * wMc;
  const Eigen::AngleAxisd aa(dMc.linear());
  TaskSpaceError e;
  e.translation = dMc.translation();
  e.rotation = aa.angle() * aa.axis();
  return e;
}

Eigen::Isometry3d displacedCamera(const Eigen::Isometry3d& wMcd, const Eigen::Vector3d& offset,
                                  const Eigen::Matrix3d& rotation) {
  Eigen::Isometry3d dMc = Eigen::Isometry3d::Identity();
  dMc.linear() = rotation;
  dMc.translation() = offset;
  return wMcd * dMc;
}

}  // namespace visnav::sim
