#include "visnav/geometry/camera_intrinsics.h"

#include <numbers>

namespace visnav::geometry {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

// eq. 2.8: the parabola z_p = (h^2 - r^2) / (2h) with its focus at the origin reflects a ray of
// polar angle t (from the mirror axis) at radius r = h tan(t/2); the axis points at the nadir,
// so t = pi/2 + elevation.
double ParabolicOmniModel::radiusForElevation(double elevationRad) const {
  return h * std::tan(0.5 * (0.5 * std::numbers::pi + elevationRad));
}

double ParabolicOmniModel::elevationForRadius(double radiusPx) const {
  return 2.0 * std::atan(radiusPx / h) - 0.5 * std::numbers::pi;
}

double ParabolicOmniModel::blindSpotRadius() const {
  return radiusForElevation(minElevationDeg * kDeg);
}

double ParabolicOmniModel::outerRadius() const { return radiusForElevation(maxElevationDeg * kDeg); }

}  // namespace visnav::geometry
