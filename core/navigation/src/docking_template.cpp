#include "visnav/navigation/docking_template.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace visnav::navigation {

namespace {

// The docking code's threshold for a ray meeting the plane (its own since the detector's
// template fit works close to the plane's edge).
constexpr double kParallel = 1e-9;

bool assign(const std::optional<PlanePoint>& p, PlanePoint& out) {
  if (!p || !std::isfinite(p->x) || !std::isfinite(p->y)) return false;
  out = *p;
  return true;
}

}  // namespace

bool toVerticalVirtualPlane(double xn, double yn, double pan, double tilt, PlanePoint& out) {
  return assign(normalisedToVirtual(xn, yn, pan, tilt, VirtualPlaneKind::Vertical, kParallel), out);
}

bool fromVerticalVirtualPlane(const PlanePoint& p, double pan, double tilt, PlanePoint& out) {
  return assign(virtualToNormalised(p, pan, tilt, VirtualPlaneKind::Vertical, kParallel), out);
}

double templateDepth(const DockingTemplate& t, const std::array<PlanePoint, 4>& onPlane) {
  const auto length = [](const PlanePoint& a, const PlanePoint& b) {
    return std::hypot(a.x - b.x, a.y - b.y);
  };
  const double metres = length(t.markers[0], t.markers[1]) + length(t.markers[2], t.markers[3]);
  const double seen = length(onPlane[0], onPlane[1]) + length(onPlane[2], onPlane[3]);
  return seen > 0.0 ? metres / seen : std::numeric_limits<double>::infinity();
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
