#include "orbit_camera.h"

#include "visnav/geometry/look_at.h"

#include <algorithm>
#include <cmath>

namespace visnav::ui {

Eigen::Vector3d OrbitCamera::eye() const {
  const double c = std::cos(pitch);
  return target + distance * Eigen::Vector3d(c * std::sin(yaw), std::sin(pitch), c * std::cos(yaw));
}

Eigen::Isometry3d OrbitCamera::wMv() const {
  return geometry::orbitPose(target, distance, yaw, pitch);
}

void OrbitCamera::orbit(double dyaw, double dpitch) {
  yaw = std::remainder(yaw + dyaw, 2.0 * std::numbers::pi);
  pitch = std::clamp(pitch + dpitch, kMinPitch, kMaxPitch);
}

void OrbitCamera::zoom(double steps) {
  distance = std::clamp(distance * std::pow(0.85, steps), kMinDistance, kMaxDistance);
}

void OrbitCamera::pan(double dxPx, double dyPx, double focalPx) {
  if (focalPx <= 0) return;
  const double metresPerPx = distance / focalPx;
  const Eigen::Vector3d right(std::cos(yaw), 0.0, -std::sin(yaw));
  const Eigen::Vector3d away(std::sin(yaw), 0.0, std::cos(yaw));  // towards the eye, on the floor
  // Dragging right moves the scene right, i.e. the target left; dragging down pulls the scene
  // towards the viewer, i.e. the target away from the eye.
  const double slant = std::max(std::sin(pitch), 0.2);  // foreshortening of the floor
  target += metresPerPx * (-dxPx * right - dyPx / slant * away);
}

}  // namespace visnav::ui
