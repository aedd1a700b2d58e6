#pragma once
// `visnav-cli mission --demo docking`: teach the docking route in the default office world by a
// scripted drive (room 0 -> door 0 -> corridor -> door 4 -> the docking station in room 4; the
// route table is in mission_demo.cpp and docs/missions.md), then, in a fresh session with the
// seed's start offset near the first waypoint (+-0.5 m lateral, +-15 deg heading), run the
// mission with the executor and report the run. Final errors and collisions come from the
// SimulatorOracle only; the run is stored in the database like every mission run.

#include <atomic>
#include <filesystem>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "session.h"
#include "visnav/mission/registry_behaviour_factory.h"
#include "visnav/navigation/homing_controller.h"

namespace visnav::app {

/// Registers behaviours with a factory (the mission CLI and the GUI use it; the real one is
/// missionBehaviours, mission_behaviours.h). A behaviour an edge needs that is not registered
/// fails that edge with "behaviour(s) not in this build: ..." (docs/cli.md).
using BehaviourRegistration = std::function<void(mission::RegistryBehaviourFactory&)>;

struct MissionDemoOptions {
  SimSessionOptions session;  ///< world (empty = default), seed (the start offset), render
  std::string demo = "docking";
  /// Where the taught map and the run are stored; empty = a temporary database, removed after.
  std::filesystem::path database;
  double missionTimeLimit = 600.0;  ///< s of clock time before the demo aborts the mission
  /// Register the navigation behaviours (missionBehaviours); false = none (every edge fails).
  bool navigationBehaviours = true;
  std::set<std::string> leaveOut;  ///< behaviour names not registered (negative controls)
  navigation::HomingController homingController = navigation::HomingController::Moments;
  /// VisualHomingSettings::compensateAge (false: the negative control of tests/mission).
  bool homingCompensateAge = true;
  /// Matched features at which homing takes over on a corridor edge (MissionBehaviourContext);
  /// none = its default.
  std::optional<int> engageMatches;
  std::optional<double> engageFraction;  ///< the same for the matched share (0 = off)
  /// Registered after the navigation behaviours (replaces makers of the same name); may be empty.
  BehaviourRegistration behaviours;
  /// Node names of the route to start from / go to (empty = its first / last node): e.g.
  /// from "corridor z 2" to "corridor z 16" runs the corridor legs only.
  std::string from, to;
  /// Mobile manipulation (docs/mobile-manipulation.md): teach the workcell's products with the
  /// route, and once the robot has docked, align the gripper with this object (empty: no step).
  std::string alignObject;
  /// What stands on the table for the step ("" = alignObject; "none" = nothing).
  std::string onTable;
  /// Print the per-second layer trace (the result's "layer_trace") to stderr while it runs.
  bool traceLayers = false;
  const std::atomic<bool>* interrupted = nullptr;
};

/// Keys of the result that depend on the machine (timing, paths).
inline constexpr const char* kMissionDemoRunDependentKeys[] = {"wall_time_s", "database",
                                                               "cycle_ms_p95", "cycle_ms_median"};

/// The taught demo route: its map in `database`, the waypoints in route order with the ground
/// truth pose at each capture (SimulatorOracle, for the final errors only).
struct TaughtDemoRoute {
  std::filesystem::path database;
  std::int64_t mapId = 0;
  std::vector<std::int64_t> nodes;
  std::vector<std::string> names;
  std::vector<geometry::RobotPose> truths;
  double wallSeconds = 0.0;
};

/// Teaches the demo route into `database` (the same route for every seed), with alignObject the
/// workcell's products too (app::teachWorkcellObjects, with the arm at the docking pose).
TaughtDemoRoute teachMissionDemo(const MissionDemoOptions& options,
                                 const std::filesystem::path& database);

/// Teaches (into options.database, or a temporary one) and runs the mission.
/// Throws std::runtime_error (unknown demo), PluginError, StoreError on bad input.
nlohmann::json runMissionDemo(const MissionDemoOptions& options);
/// Runs the mission on an already taught route (e.g. many seeds on one route).
nlohmann::json runMissionDemo(const MissionDemoOptions& options, const TaughtDemoRoute& taught);
std::string missionDemoSummary(const nlohmann::json& result);

}  // namespace visnav::app
