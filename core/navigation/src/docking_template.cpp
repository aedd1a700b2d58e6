#include "visnav/navigation/docking_template.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace visnav::navigation {

namespace {

// Camera (OpenCV axes: x right, y down) -> pan-tilt frame P (x left, y up) at (pan, tilt):
// rMp = R_y(pan) R_x(-tilt), pMc = R_z(180 deg) (docs/frames.md; eq. 4.6 in these axes).
Eigen::Matrix3d virtualFromCamera(double pan, double tilt) {
  const Eigen::Matrix3d flip = Eigen::Vector3d(-1.0, -1.0, 1.0).asDiagonal();
  const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(pan, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(-tilt, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  return flip * rotation * flip;  // V (camera at pan = tilt = 0, OpenCV axes) <- C
}

bool intersect(const Eigen::Vector3d& ray, PlanePoint& out) {
  if (!(ray.z() > 1e-9)) return false;
  out = {ray.x() / ray.z(), ray.y() / ray.z()};  // eq. 4.4: scale the ray onto z = 1
  return std::isfinite(out.x) && std::isfinite(out.y);
}

}  // namespace

bool toVerticalVirtualPlane(double xn, double yn, double pan, double tilt, PlanePoint& out) {
  return intersect(virtualFromCamera(pan, tilt) * Eigen::Vector3d(xn, yn, 1.0), out);
}

bool fromVerticalVirtualPlane(const PlanePoint& p, double pan, double tilt, PlanePoint& out) {
  return intersect(virtualFromCamera(pan, tilt).transpose() * Eigen::Vector3d(p.x, p.y, 1.0), out);
}

DockingTemplate DockingTemplate::fromMarkers(const std::vector<PlanePoint>& markers,
                                             double radius) {
  if (markers.size() != 4)
    throw std::invalid_argument("docking template: need 4 markers, got " +
                                std::to_string(markers.size()));
  std::array<PlanePoint, 4> m{};
  std::copy(markers.begin(), markers.end(), m.begin());
  // Upper pair first (larger y), each pair left to right (smaller x).
  std::sort(m.begin(), m.end(), [](const PlanePoint& a, const PlanePoint& b) { return a.y > b.y; });
  if (m[0].x > m[1].x) std::swap(m[0], m[1]);
  if (m[2].x > m[3].x) std::swap(m[2], m[3]);
  DockingTemplate t;
  t.markers = m;
  t.markerRadius = radius;
  if (const auto e = t.validate(); !e.empty()) throw std::invalid_argument(e);
  return t;
}

std::string DockingTemplate::validate() const {
  if (!(markerRadius > 0.0) || !std::isfinite(markerRadius))
    return "docking template: marker radius must be > 0";
  for (const auto& p : markers)
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      return "docking template: marker coordinates must be finite";
  const auto& m = markers;
  if (std::min(m[0].y, m[1].y) <= std::max(m[2].y, m[3].y))
    return "docking template: the upper pair (markers 0, 1) must lie above the lower pair (2, 3)";
  if (m[1].x - m[0].x < 4.0 * markerRadius || m[3].x - m[2].x < 4.0 * markerRadius)
    return "docking template: the markers of a pair must be apart by at least two diameters";
  if (std::min(m[0].y, m[1].y) - std::max(m[2].y, m[3].y) < 4.0 * markerRadius)
    return "docking template: the pairs must be apart by at least two marker diameters";
  return {};
}

}  // namespace visnav::navigation
