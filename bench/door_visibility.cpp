// The visibility rule of the door set (bench/door_labels.h; docs/navigation.md "Doors"): which
// labelled door an image must show, computed from the world geometry with ray casts against
// every occluder.

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "door_cameras.h"
#include "door_labels.h"

namespace visnav::bench {

namespace {

using door::kDeg;
using door::v2;

constexpr double kPostHalf = 0.03;    // frame post centre outside the door's gap edge (0.06 posts)
constexpr double kLintelTop = 2.06;   // door height 2.0 + the 0.06 lintel
constexpr double kFaceOffset = 0.07;  // the frame's face in front of the wall's centre line

// The visibility rule (docs/navigation.md "Doors").
constexpr double kMaxRangeOmni = 5.0, kMaxRangePanTilt = 7.0;  // m, camera to door centre
constexpr double kMaxObliqueDeg = 60.0;                        // door normal vs the line of sight
constexpr double kMinAngularWidthDeg = 4.0;
// Wider doors (closer than about 1.9 m to a double door) do not fit into one reconstructed omni
// view with their neighbours' overlap of 50 deg.
constexpr double kMaxAngularWidthDegOmni = 48.0;
constexpr double kLintelMarginDeg = 1.5;  // below the omni's upper rim
constexpr int kImageMarginPx = 4;         // inside the pan-tilt image
constexpr double kInViewRange = 12.0;

// --- occlusion: every occluder is a vertical prism -------------------------------------------

struct Occluder {
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> edges;  // footprint edges
  Eigen::Vector2d centre{0, 0};
  double radius = 0;  // > 0: a cylinder instead of edges
  double bottom = 0, top = 0;
};

/// Parameter t in (0, 1) where segment p + t (q - p) crosses segment a-b, or -1.
double crossing(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& a,
                const Eigen::Vector2d& b) {
  const Eigen::Vector2d r = q - p, s = b - a;
  const double den = r.x() * s.y() - r.y() * s.x();
  if (std::abs(den) < 1e-12) return -1;
  const Eigen::Vector2d ap = a - p;
  const double t = (ap.x() * s.y() - ap.y() * s.x()) / den;
  const double u = (ap.x() * r.y() - ap.y() * r.x()) / den;
  return (t > 0 && t < 1 && u >= 0 && u <= 1) ? t : -1;
}

bool blocked(const std::vector<Occluder>& occ, const Eigen::Vector3d& c, const Eigen::Vector3d& q) {
  const Eigen::Vector2d p(c.x(), c.z()), e(q.x(), q.z());
  const auto heightAt = [&](double t) { return c.y() + t * (q.y() - c.y()); };
  for (const auto& o : occ) {
    if (o.radius > 0) {
      const Eigen::Vector2d d = e - p, f = p - o.centre;
      const double a = d.squaredNorm(), b = 2 * f.dot(d),
                   cc = f.squaredNorm() - o.radius * o.radius;
      const double disc = b * b - 4 * a * cc;
      if (disc < 0) continue;
      for (double t : {(-b - std::sqrt(disc)) / (2 * a), (-b + std::sqrt(disc)) / (2 * a)})
        if (t > 0.001 && t < 0.999 && heightAt(t) >= o.bottom && heightAt(t) <= o.top) return true;
      continue;
    }
    for (const auto& [a, b] : o.edges) {
      const double t = crossing(p, e, a, b);
      if (t > 0.001 && t < 0.999 && heightAt(t) >= o.bottom && heightAt(t) <= o.top) return true;
    }
  }
  return false;
}

void addSlab(std::vector<Occluder>& occ, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
             double thickness, double bottom, double top) {
  const Eigen::Vector2d s = (b - a).normalized(), n(s.y(), -s.x());
  const Eigen::Vector2d h = 0.5 * thickness * n;
  Occluder o;
  o.edges = {{a + h, b + h}, {a - h, b - h}, {a + h, a - h}, {b + h, b - h}};
  o.bottom = bottom;
  o.top = top;
  occ.push_back(o);
}

std::vector<Occluder> occluders(const sim::World& w) {
  std::vector<Occluder> occ;
  for (const auto& wall : w.walls) addSlab(occ, wall.a, wall.b, wall.thickness, 0, wall.height);
  for (const auto& b : w.boxes) {
    const Eigen::Rotation2Dd r(-b.yaw);
    const Eigen::Vector2d ax = r * v2(1, 0) * 0.5 * b.size.x(),
                          az = r * v2(0, 1) * 0.5 * b.size.y();
    addSlab(occ, b.centre - ax, b.centre + ax, b.size.y(), b.bottom, b.bottom + b.height);
    (void)az;
  }
  for (const auto& d : w.docks) {
    const Eigen::Rotation2Dd r(-d.yaw);
    const Eigen::Vector2d ax = r * v2(1, 0) * 0.5 * d.size.x();
    addSlab(occ, d.centre - ax, d.centre + ax, d.size.y(), 0, d.height);
  }
  for (const auto& c : w.cylinders) {
    Occluder o;
    o.centre = c.centre;
    o.radius = c.radius;
    o.top = c.height;
    occ.push_back(o);
  }
  for (const auto& d : w.doors) {
    const Eigen::Vector2d s = (d.b - d.a).normalized(), n(s.y(), -s.x());
    const double len = (d.b - d.a).norm();
    if (d.open)
      addSlab(occ, d.a + 0.03 * s, d.a + 0.03 * s + len * n, 0.04, 0, d.height);
    else
      addSlab(occ, d.a, d.b, 0.04, 0, d.height);
  }
  return occ;
}

}  // namespace

const char* doorCameraName(DoorCamera c) {
  return c == DoorCamera::Omni ? "omni" : "pan-tilt";
}

DoorImageLabels labelDoors(const DoorLayout& layout, DoorCamera camera,
                           const geometry::RobotPose& pose, double pan, double tilt) {
  const sim::World& w = layout.world;
  const auto occ = occluders(w);
  const Eigen::Isometry3d wMc =
      camera == DoorCamera::Omni ? door::omniPose(w, pose) : door::panTiltPose(w, pose, pan, tilt);
  const Eigen::Vector3d c = wMc.translation();
  const auto& k = w.robot.perspective;
  DoorImageLabels out;
  for (std::size_t i = 0; i < w.doors.size(); ++i) {
    const auto& d = w.doors[i];
    const Eigen::Vector2d s = (d.b - d.a).normalized(), n0(s.y(), -s.x());
    const Eigen::Vector2d mid = 0.5 * (d.a + d.b);
    const Eigen::Vector2d toCam = v2(c.x(), c.z()) - mid;
    const double range = toCam.norm();
    const Eigen::Vector2d n = toCam.dot(n0) >= 0 ? n0 : Eigen::Vector2d(-n0);
    const Eigen::Vector2d pa = d.a - kPostHalf * s, pb = d.b + kPostHalf * s;
    DoorLabel lab;
    lab.door = i;
    lab.isDouble = (d.b - d.a).norm() > 1.3;
    double azA = door::azimuthFrom(pose, c, pa), azB = door::azimuthFrom(pose, c, pb);
    const double azMid = door::azimuthFrom(pose, c, mid);
    // Left post: the one further counter-clockwise from the centre.
    if (std::remainder(azA - azMid, 2 * std::numbers::pi) < 0) std::swap(azA, azB);
    lab.bearingLeft = azA;
    lab.bearingRight = azB;
    const double angWidth = std::abs(std::remainder(azA - azB, 2 * std::numbers::pi));
    // In view: both posts (at mid height) inside the camera's field of view.
    const auto postPoint = [&](const Eigen::Vector2d& p, double y) {
      const Eigen::Vector2d q = p + kFaceOffset * n;
      return Eigen::Vector3d(q.x(), y, q.y());
    };
    bool inView = range < kInViewRange && toCam.dot(n) > 0.05;
    bool fov = true;
    std::string why;
    if (camera == DoorCamera::PanTilt) {
      for (const auto& p : {pa, pb})
        for (double y : {1.0, kLintelTop}) {
          const auto px = door::project(wMc, k, postPoint(p, y));
          const bool in = px && px->x >= kImageMarginPx && px->x <= k.width - 1 - kImageMarginPx &&
                          px->y >= kImageMarginPx && px->y <= k.height - 1 - kImageMarginPx;
          if (!in) fov = false;
          if (y == 1.0 && !(px && px->x >= 0 && px->x < k.width && px->y >= 0 && px->y < k.height))
            inView = false;
        }
    } else {
      for (const auto& p : {pa, pb}) {
        const Eigen::Vector2d v = p - v2(c.x(), c.z());
        if (std::atan2(kLintelTop - c.y(), v.norm()) >
            (w.robot.omni.maxElevationDeg - kLintelMarginDeg) * kDeg)
          fov = false;
      }
    }
    if (!inView) continue;
    const double oblique = std::acos(std::clamp(n.dot(toCam.normalized()), -1.0, 1.0)) / kDeg;
    bool occluded = false;
    for (const auto& p : {pa, pb})
      for (double y : {0.4, 1.0, 1.6, 1.97})
        if (blocked(occ, c, postPoint(p, y))) occluded = true;
    for (double t : {0.25, 0.5, 0.75})
      if (blocked(occ, c, postPoint(d.a + t * (d.b - d.a), 2.03))) occluded = true;
    const double maxRange = camera == DoorCamera::Omni ? kMaxRangeOmni : kMaxRangePanTilt;
    if (!layout.frameContrast[i])
      why = "frame like the wall";
    else if (!fov)
      why = "out of view";
    else if (range > maxRange)
      why = "too far";
    else if (oblique > kMaxObliqueDeg)
      why = "too oblique";
    else if (angWidth < kMinAngularWidthDeg * kDeg)
      why = "too narrow";
    else if (camera == DoorCamera::Omni && angWidth > kMaxAngularWidthDegOmni * kDeg)
      why = "too close";
    else if (occluded)
      why = "occluded";
    lab.visible = why.empty();
    // A door painted like its wall, frame included, still shows its frame by shading: seeing
    // it is no error, missing it neither.
    lab.inView = true;
    lab.why = why;
    lab.range = range;
    lab.angularWidth = angWidth;
    lab.oblique = oblique * kDeg;
    out.doors.push_back(lab);
  }
  return out;
}

}  // namespace visnav::bench
