#pragma once
// A kinematic docking rig for the controller tests: the default world's docking station (its
// four markers at their 3D positions), a unicycle with the robot's wheel limit, and the
// markers projected onto the vertical virtual camera plane from the true pose (what a perfect
// detector would give). No rendering; the rendered tests use the simulator.

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <functional>

#include "visnav/geometry/robot_pose.h"
#include "visnav/navigation/docking_jacobian_controller.h"

namespace docking_rig {

using visnav::navigation::PlanePoint;

struct Station {
  Eigen::Vector2d centre{5.0, 16.0};  // default world (resources/worlds/make_default_world.py)
  double yaw = -M_PI / 2, depth = 0.3, height = 0.6;
  std::array<Eigen::Vector2d, 4> markers{Eigen::Vector2d(-0.2, 0.15), Eigen::Vector2d(0.2, 0.15),
                                         Eigen::Vector2d(-0.2, -0.15), Eigen::Vector2d(0.2, -0.12)};
  double markerRadius = 0.03;
  visnav::navigation::DockingTemplate tmpl() const {
    visnav::navigation::DockingTemplate t;
    for (int i = 0; i < 4; ++i) t.markers[std::size_t(i)] = {markers[i].x(), markers[i].y()};
    t.markerRadius = markerRadius;
    return t;
  }
  Eigen::Vector3d normal() const { return {std::sin(yaw), 0, std::cos(yaw)}; }
  Eigen::Vector3d xAxis() const { return {std::cos(yaw), 0, -std::sin(yaw)}; }
  Eigen::Vector3d marker(int i) const {
    const Eigen::Vector3d c(centre.x(), 0.5 * height, centre.y());
    return c + (0.5 * depth + 0.002) * normal() + markers[std::size_t(i)].x() * xAxis() +
           markers[std::size_t(i)].y() * Eigen::Vector3d::UnitY();
  }
  /// The docking pose: robot facing the face, `standoff` m from it (axle centre).
  visnav::geometry::RobotPose dockingPose(double standoff) const {
    const Eigen::Vector3d f =
        Eigen::Vector3d(centre.x(), 0, centre.y()) + (0.5 * depth + standoff) * normal();
    return {f.x(), f.z(), std::atan2(-normal().x(), -normal().z())};
  }
};

/// Markers on the virtual plane (gamma_V = 0) seen from the robot at `pose`.
inline bool project(const Station& s, const visnav::geometry::RobotPose& pose,
                    std::array<PlanePoint, 4>& out, double panTiltHeight = 1.1,
                    double panTiltForward = 0.1) {
  const Eigen::Isometry3d wMr = visnav::geometry::toIsometry(pose);
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d pR = wMr.inverse() * s.marker(i);
    const Eigen::Vector3d p = pR - Eigen::Vector3d(0, panTiltHeight, panTiltForward);
    const Eigen::Vector3d v(-p.x(), -p.y(), p.z());  // OpenCV axes
    if (v.z() <= 0.05) return false;
    out[std::size_t(i)] = {v.x() / v.z(), v.y() / v.z()};
  }
  return true;
}

struct Result {
  visnav::geometry::RobotPose final;
  bool converged = false, lost = false;
  double time = 0.0;
  double lateral = 0.0, headingDeg = 0.0, longitudinal = 0.0;
  int headingSignChanges = 0;  ///< oscillation count of the heading error
};

/// Runs the controller at `rate` Hz on a unicycle (wheel limit 0.6 m/s, base 0.33 m).
inline Result run(visnav::navigation::JacobianHomingController& c, const Station& s,
                  const visnav::geometry::RobotPose& goal, visnav::geometry::RobotPose pose,
                  double seconds = 30.0, double rate = 10.0, double noise = 0.0,
                  unsigned seed = 1) {
  std::array<PlanePoint, 4> ref{};
  project(s, goal, ref);
  c.setReference(ref);
  Result r;
  const double dt = 1.0 / rate;
  std::uint64_t state = seed * 2654435761u + 1;
  auto gauss = [&]() {  // cheap deterministic noise
    double sum = 0;
    for (int k = 0; k < 4; ++k) {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      sum += double(state >> 11) / double(1ull << 53) - 0.5;
    }
    return sum * std::sqrt(3.0);
  };
  double lastSign = 0;
  for (double t = 0; t < seconds; t += dt) {
    std::array<PlanePoint, 4> f{};
    if (!project(s, pose, f)) {
      r.lost = true;
      break;
    }
    for (auto& p : f) {
      p.x += noise * gauss();
      p.y += noise * gauss();
    }
    const auto step = c.step(f);
    if (step.converged) {
      r.converged = true;
      r.time = t;
      break;
    }
    // Unicycle with the wheel limit (proportional scaling, like the simulated base).
    double v = step.twist.v, w = step.twist.omega;
    const double half = 0.5 * 0.33;
    const double m = std::max(std::abs(v) + std::abs(w) * half, 1e-9);
    if (m > 0.6) {
      v *= 0.6 / m;
      w *= 0.6 / m;
    }
    const int sub = 10;
    for (int k = 0; k < sub; ++k) {
      pose.x += v * dt / sub * std::sin(pose.theta);
      pose.z += v * dt / sub * std::cos(pose.theta);
      pose.theta = visnav::geometry::wrapAngle(pose.theta + w * dt / sub);
    }
    const double he = visnav::geometry::wrapAngle(pose.theta - goal.theta);
    const double sign = std::abs(he) > 0.2 * M_PI / 180 ? (he > 0 ? 1 : -1) : 0;
    if (sign != 0 && lastSign != 0 && sign != lastSign) ++r.headingSignChanges;
    if (sign != 0) lastSign = sign;
    r.time = t;
  }
  r.final = pose;
  // Errors in the docking pose's frame: lateral along the station's x axis, longitudinal along
  // its normal.
  const Eigen::Vector2d d(pose.x - goal.x, pose.z - goal.z);
  const Eigen::Vector2d n(s.normal().x(), s.normal().z()), x(s.xAxis().x(), s.xAxis().z());
  r.lateral = d.dot(x);
  r.longitudinal = d.dot(n);
  r.headingDeg = visnav::geometry::wrapAngle(pose.theta - goal.theta) * 180 / M_PI;
  return r;
}

}  // namespace docking_rig
