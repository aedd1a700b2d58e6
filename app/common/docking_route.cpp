#include "docking_route.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace visnav::app::route {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kSpeed = 0.4;      // m/s while teaching
constexpr double kTurnRate = 30.0;  // deg/s
}  // namespace

engine::DriveSegment forward(double metres) {
  return {std::abs(metres) / kSpeed, {metres >= 0 ? kSpeed : -kSpeed, 0.0}, 0.0, 0.0};
}
engine::DriveSegment turn(double degrees) {
  return {std::abs(degrees) / kTurnRate,
          {0.0, (degrees >= 0 ? kTurnRate : -kTurnRate) * kDeg},
          0.0,
          0.0};
}

engine::DriveSegment tiltDown(double radians) {
  constexpr double kTiltRate = 0.3;  // rad/s
  return {radians / kTiltRate, {0.0, 0.0}, 0.0, -kTiltRate};
}

std::vector<TeachLeg> dockingRoute() {
  using store::NodeType;
  return {
      // Into room 0 (not taught): 2 m up the corridor, left, through door 0, turn to face it.
      {{forward(2.0), turn(90.0), forward(3.0), turn(180.0)},
       teach::CaptureRequest{NodeType::Room, "room 0", {}}},
      {{forward(1.8)}, teach::CaptureRequest{NodeType::Door, "door 0", {}}},
      {{forward(1.2), turn(90.0)},
       teach::CaptureRequest{NodeType::Corridor, "corridor z 2", {}},
       {forward(2.0)}},
      {{forward(7.0)},
       teach::CaptureRequest{NodeType::Corridor, "corridor z 9", {}},
       {forward(9.0)}},
      {{forward(7.0), turn(90.0)},
       teach::CaptureRequest{NodeType::Corridor, "corridor z 16", {}},
       {forward(16.0), turn(90.0)}},
      {{forward(1.2)},
       teach::CaptureRequest{NodeType::Door, "door 4", {}},
       {forward(16.0), turn(90.0), forward(1.2)}},
      // The docking pose: about 0.95 m in front of the station's face (x 4.85; the drive
      // overshoots by ~0.2 m), the head tilted down to the markers (0.15-0.45 m above the
      // floor), so that the taught pan-tilt view shows the template for controller (a).
      {{forward(2.5), tiltDown(0.48)},
       teach::CaptureRequest{NodeType::Room, "docking station", {}}},
  };
}

std::size_t waypointIndex(const std::vector<std::string>& names, const std::string& name,
                          std::size_t fallback) {
  if (name.empty()) return fallback;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "'" : ", '") + n + "'";
  throw std::runtime_error("mission demo: no waypoint '" + name + "' on the route (" + known + ")");
}

std::vector<std::string> waypointNames(const std::vector<TeachLeg>& route) {
  std::vector<std::string> out;
  for (const auto& l : route) out.push_back(l.capture ? l.capture->name : "");
  return out;
}

std::vector<engine::DriveSegment> driveTo(const std::vector<TeachLeg>& route, std::size_t i) {
  if (!route[i].fromStart.empty()) return route[i].fromStart;
  std::vector<engine::DriveSegment> d;
  for (std::size_t k = 0; k <= i; ++k)
    d.insert(d.end(), route[k].drive.begin(), route[k].drive.end());
  return d;
}

double commandedHeading(const std::vector<engine::DriveSegment>& drive, double t) {
  double h = 0.0, start = 0.0;
  for (const auto& seg : drive) {
    h += seg.twist.omega * std::clamp(t - start, 0.0, seg.duration);
    start += seg.duration;
  }
  return h;
}

}  // namespace visnav::app::route
