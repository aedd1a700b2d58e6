#pragma once
// The docking demo's scripted operator (mission_demo.h): drives the legs of a route and captures
// a waypoint after each one when teaching.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "docking_route.h"
#include "visnav/engine/engine.h"
#include "visnav/sim/simulator_oracle.h"
#include "visnav/teach/teach_session.h"

namespace visnav::app {

/// Drives legs of teleop segments; captures after each leg when a teach session is given.
/// The operator it plays watches the robot (`truth`, the simulator's oracle: the demo's
/// operator, never a controller): the heading follows the one the segments command, so that
/// the diff drive's lag and slip do not add up over the turns of a long route (the full route
/// was taught 6.6 deg off after three turns and ran into the corridor wall). Teaching, it stops
/// with an error naming the waypoint when the robot hits something: a waypoint is never
/// captured where the robot is pinned (from the spawn, the drive to "door 4" came out 0.24 m
/// off the doorway's centre and pinned the robot on its post, where "docking station" was then
/// captured; docs/missions.md, session 22).
class ScriptedDrive {
 public:
  ScriptedDrive(engine::Engine& eng, std::vector<route::TeachLeg> legs, teach::TeachSession* teach,
                std::function<sim::GroundTruth()> truth)
      : eng_(eng), legs_(std::move(legs)), teach_(teach), truth_(std::move(truth)) {}

  /// One engine cycle; true once every leg is driven (and captured).
  bool step(const engine::CycleContext& c);
  std::string error;
  std::vector<teach::CaptureOutcome> captured;

 private:
  bool nextLeg();
  engine::Engine& eng_;
  std::vector<route::TeachLeg> legs_;
  teach::TeachSession* teach_;
  std::function<sim::GroundTruth()> truth_;
  std::optional<double> heading_;  ///< true heading the course started with, + the legs' turns
  std::optional<std::uint64_t> collisions_;  ///< the oracle's count when the drive began
  std::size_t leg_ = 0;
  std::optional<double> legStart_;
  bool waiting_ = false;
  std::uint64_t captureId_ = 0;
};

}  // namespace visnav::app
