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
#include <string>

#include "session.h"
#include "visnav/mission/registry_behaviour_factory.h"

namespace visnav::app {

/// Registers the behaviours this build has with a factory (the mission CLI and the GUI use it).
/// On main before the navigation behaviours land it registers none, so every edge fails with
/// "behaviour(s) not in this build: ..." (docs/cli.md).
using BehaviourRegistration = std::function<void(mission::RegistryBehaviourFactory&)>;

struct MissionDemoOptions {
  SimSessionOptions session;  ///< world (empty = default), seed (the start offset), render
  std::string demo = "docking";
  /// Where the taught map and the run are stored; empty = a temporary database, removed after.
  std::filesystem::path database;
  double missionTimeLimit = 600.0;   ///< s of clock time before the demo aborts the mission
  BehaviourRegistration behaviours;  ///< empty = none
  const std::atomic<bool>* interrupted = nullptr;
};

/// Keys of the result that depend on the machine (timing, paths).
inline constexpr const char* kMissionDemoRunDependentKeys[] = {"wall_time_s", "database"};

/// Throws std::runtime_error (unknown demo), PluginError, StoreError on bad input.
nlohmann::json runMissionDemo(const MissionDemoOptions& options);
std::string missionDemoSummary(const nlohmann::json& result);

}  // namespace visnav::app
