#include "visnav/geometry/omni_projection.h"

#include <cmath>
#include <numbers>

namespace visnav::geometry {

OmniDirection omniDirection(const Eigen::Vector3d& ray_o) {
  return {std::atan2(ray_o.x(), ray_o.z()),
          std::atan2(ray_o.y(), std::hypot(ray_o.x(), ray_o.z()))};
}

Eigen::Vector3d omniRay(const OmniDirection& d) {
  return {std::sin(d.azimuth) * std::cos(d.elevation), std::sin(d.elevation),
          std::cos(d.azimuth) * std::cos(d.elevation)};
}

Eigen::Vector2d projectOmniUnchecked(const ParabolicOmniModel& model,
                                     const Eigen::Vector3d& ray_o) {
  const OmniDirection d = omniDirection(ray_o);
  const double r = model.radiusForElevation(d.elevation);  // eq. 2.8
  const double c = model.centre();
  return {c - r * std::sin(d.azimuth), c - r * std::cos(d.azimuth)};
}

std::optional<Eigen::Vector2d> projectOmni(const ParabolicOmniModel& model,
                                           const Eigen::Vector3d& ray_o) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  const OmniDirection d = omniDirection(ray_o);
  if (d.elevation < model.minElevationDeg * kDeg || d.elevation > model.maxElevationDeg * kDeg)
    return std::nullopt;
  return projectOmniUnchecked(model, ray_o);
}

Eigen::Vector3d backProjectOmni(const ParabolicOmniModel& model, const Eigen::Vector2d& pixel) {
  const double du = model.centre() - pixel.x(), dv = model.centre() - pixel.y();
  const double r = std::hypot(du, dv);
  return omniRay({std::atan2(du, dv), model.elevationForRadius(r)});
}

}  // namespace visnav::geometry
