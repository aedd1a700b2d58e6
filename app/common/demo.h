#pragma once
// The headless demo: drive the simulated robot through a drive script in the default (or a
// given) world and report where it ended up. In lock-step everything but the keys listed in
// kDemoRunDependentKeys is deterministic: two runs with the same inputs give identical JSON.

#include <atomic>
#include <filesystem>
#include <nlohmann/json_fwd.hpp>

#include "session.h"

namespace visnav::app {

/// Keys of runDemo's JSON that depend on the machine and the run (timing, paths).
inline constexpr const char* kDemoRunDependentKeys[] = {
    "mean_cycle_ms", "p99_cycle_ms", "max_cycle_ms", "wall_time_s", "render_platform", "database"};

struct DemoOptions {
  SimSessionOptions session;
  std::filesystem::path driveScript;  ///< empty = resources/scripts/default_drive.json
  std::filesystem::path database;     ///< empty = store::defaultDatabasePath()
  std::filesystem::path snapshotDir;  ///< when set, the last frame of each camera is saved here
  double settleSeconds = 0.5;         ///< keep running after the script (dead-man stops it)
  /// Set from another thread (SIGINT): emergency stop and end the run within one cycle.
  const std::atomic<bool>* interrupted = nullptr;
};

/// Runs the demo to the end; throws on bad input (plugin, world, drive script).
nlohmann::json runDemo(const DemoOptions& options);

/// Human-readable summary of runDemo's JSON.
std::string demoSummary(const nlohmann::json& result);

}  // namespace visnav::app
