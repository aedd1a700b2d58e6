#pragma once
// The docking demo's route in the default world (resources/worlds/make_default_world.py): the
// teleop segments the scripted operator drives, leg by leg, and the waypoint captured after each
// leg (docs/missions.md). Used by the mission demo (mission_demo.h) and its scripted drive.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "visnav/engine/drive_script.h"
#include "visnav/teach/teach_session.h"

namespace visnav::app::route {

/// Straight on at the teach speed (0.4 m/s); negative = backwards.
engine::DriveSegment forward(double metres);
/// On the spot at 30 deg/s; positive = left.
engine::DriveSegment turn(double degrees);
/// Tilts the pan-tilt head down by `radians` on the spot.
engine::DriveSegment tiltDown(double radians);

/// One stretch of the teach drive, then (optionally) a waypoint capture.
struct TeachLeg {
  std::vector<engine::DriveSegment> drive;
  std::optional<teach::CaptureRequest> capture;
  /// A drive from the session's start pose straight to this waypoint (corridor waypoints lie
  /// on the centre line the robot starts on); empty = only along the route.
  std::vector<engine::DriveSegment> fromStart = {};
};

/// The robot starts at the origin facing +z (left = +x). Room 0 is behind door 0 (z = 2, left
/// wall), the docking room behind door 4 (z = 16, left wall), the station against its far wall
/// at x = 5.0. Seven waypoints, from "room 0" to "docking station".
std::vector<TeachLeg> dockingRoute();

/// The index of waypoint `name` among `names` (`fallback` when empty); throws naming the known
/// ones.
std::size_t waypointIndex(const std::vector<std::string>& names, const std::string& name,
                          std::size_t fallback);
std::vector<std::string> waypointNames(const std::vector<TeachLeg>& route);
/// The drive from the session's start pose to waypoint i of `route`.
std::vector<engine::DriveSegment> driveTo(const std::vector<TeachLeg>& route, std::size_t i);
/// The heading the segments command `t` s into them, relative to their start.
double commandedHeading(const std::vector<engine::DriveSegment>& drive, double t);

}  // namespace visnav::app::route
