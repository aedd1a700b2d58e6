#include "visnav/geometry/look_at.h"

#include <cmath>
#include <stdexcept>

namespace visnav::geometry {

Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                         const Eigen::Vector3d& up) {
  const Eigen::Vector3d forward = target - eye;
  if (forward.norm() < 1e-12) throw std::invalid_argument("lookAt: eye and target coincide");
  if (up.norm() < 1e-12) throw std::invalid_argument("lookAt: up is the zero vector");
  const Eigen::Vector3d z = forward.normalized();
  Eigen::Vector3d x = z.cross(up.normalized());
  if (x.norm() < 1e-9) x = z.cross(Eigen::Vector3d::UnitZ());  // looking along up
  if (x.norm() < 1e-9) x = z.cross(Eigen::Vector3d::UnitY());  // up and z both along W's z
  x.normalize();
  Eigen::Isometry3d wMv = Eigen::Isometry3d::Identity();
  wMv.linear().col(0) = x;
  wMv.linear().col(1) = z.cross(x);
  wMv.linear().col(2) = z;
  wMv.translation() = eye;
  return wMv;
}

Eigen::Isometry3d orbitPose(const Eigen::Vector3d& target, double distance, double azimuth,
                            double elevation) {
  const Eigen::Vector3d direction(std::sin(azimuth) * std::cos(elevation), std::sin(elevation),
                                  std::cos(azimuth) * std::cos(elevation));
  // Up in the image: W's y, or near the pole the horizontal direction from the eye towards
  // the target (continuous with the view just below the pole).
  const Eigen::Vector3d towards(-std::sin(azimuth), 0.0, -std::cos(azimuth));
  const Eigen::Vector3d up = std::cos(elevation) > 1e-6 ? Eigen::Vector3d::UnitY() : towards;
  return lookAt(target + distance * direction, target, up);
}

}  // namespace visnav::geometry
