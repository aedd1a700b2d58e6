#include "visnav/sim/collision_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace visnav::sim {

namespace {

double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

CollisionMap::CollisionMap(const World& world) {
  for (const auto& w : world.walls) segments_.push_back({w.a, w.b, 0.5 * w.thickness});
  for (const auto& d : world.doors) {
    if (!d.open) segments_.push_back({d.a, d.b, 0.03});
  }
  for (const auto& c : world.cylinders) circles_.push_back({c.centre, c.radius});
  for (const auto& b : world.boxes) {
    if (b.bottom < 0.5) rects_.push_back({b.centre, 0.5 * b.size, b.yaw});  // not shelves above
  }
  for (const auto& d : world.docks) rects_.push_back({d.centre, 0.5 * d.size, d.yaw});
}

double CollisionMap::clearance(const Eigen::Vector2d& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& s : segments_)
    best = std::min(best, segmentDistance(p, s.a, s.b) - s.halfThickness);
  for (const auto& c : circles_) best = std::min(best, (p - c.c).norm() - c.r);
  for (const auto& r : rects_) {
    // Into the box frame: its x axis is (cos yaw, -sin yaw) and z axis (sin yaw, cos yaw) in
    // floor coordinates [x, z] (rotation about +y, as for the robot heading).
    const Eigen::Vector2d d = p - r.c;
    const double cs = std::cos(r.yaw), sn = std::sin(r.yaw);
    const Eigen::Vector2d local(cs * d.x() - sn * d.y(), sn * d.x() + cs * d.y());
    const Eigen::Vector2d q = local.cwiseAbs() - r.half;
    const double outside = q.cwiseMax(0.0).norm();
    const double inside = std::min(std::max(q.x(), q.y()), 0.0);
    best = std::min(best, outside + inside);
  }
  return std::max(best, 0.0);
}

bool CollisionMap::collides(const Eigen::Vector2d& p, double radius) const {
  return clearance(p) < radius;
}

}  // namespace visnav::sim
