#include "visnav/sim/view_hemisphere.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace visnav::sim {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

Eigen::Isometry3d hemisphereCamera(const HemispherePose& p, const Eigen::Vector3d& centre,
                                   double rollDeg) {
  const double ca = std::cos(p.azimuthDeg * kDeg), sa = std::sin(p.azimuthDeg * kDeg);
  const double ce = std::cos(p.elevationDeg * kDeg), se = std::sin(p.elevationDeg * kDeg);
  const Eigen::Vector3d outward(ce * ca, ce * sa, se);
  const Eigen::Vector3d zc = -outward, xc(-sa, ca, 0.0), yc = zc.cross(xc);
  Eigen::Isometry3d wMc = Eigen::Isometry3d::Identity();
  wMc.linear().col(0) = xc;
  wMc.linear().col(1) = yc;
  wMc.linear().col(2) = zc;
  wMc.linear() = wMc.linear() * Eigen::AngleAxisd(rollDeg * kDeg, Eigen::Vector3d::UnitZ());
  wMc.translation() = centre + p.radius * outward;
  return wMc;
}

HemispherePose hemispherePoseOf(const Eigen::Vector3d& position, const Eigen::Vector3d& centre) {
  const Eigen::Vector3d d = position - centre;
  HemispherePose p;
  p.radius = d.norm();
  if (!(p.radius > 0)) return p;
  p.azimuthDeg = std::atan2(d.y(), d.x()) / kDeg;
  p.elevationDeg = std::asin(std::clamp(d.z() / p.radius, -1.0, 1.0)) / kDeg;
  return p;
}

double hemisphereAngleDeg(const HemispherePose& a, const HemispherePose& b) {
  const auto dir = [](const HemispherePose& p) {
    const double ce = std::cos(p.elevationDeg * kDeg);
    return Eigen::Vector3d(ce * std::cos(p.azimuthDeg * kDeg), ce * std::sin(p.azimuthDeg * kDeg),
                           std::sin(p.elevationDeg * kDeg));
  };
  return std::acos(std::clamp(dir(a).dot(dir(b)), -1.0, 1.0)) / kDeg;
}

std::vector<HemispherePose> hemisphereGrid(double radius, double stepDeg, double minElevationDeg,
                                           double offsetDeg) {
  std::vector<HemispherePose> out;
  if (!(stepDeg > 0)) return out;
  // Rings evenly from minElevation to the pole, their spacing the nearest to stepDeg.
  const int rings = std::max(1, int(std::lround((90.0 - minElevationDeg) / stepDeg)));
  const double spacing = (90.0 - minElevationDeg) / rings;
  for (int ring = 0; ring < rings; ++ring) {
    const double el = minElevationDeg + spacing * ring;
    const int n = std::max(1, int(std::lround(360.0 * std::cos(el * kDeg) / spacing)));
    for (int i = 0; i < n; ++i) {
      const double az = std::remainder(offsetDeg * ring + 360.0 * i / n, 360.0);
      out.push_back({az, el, radius});
    }
  }
  out.push_back({0.0, 90.0, radius});
  return out;
}

}  // namespace visnav::sim
