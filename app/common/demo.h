#pragma once
// The headless demo: drive the simulated robot through a drive script in the default (or a
// given) world and report where it ended up. Everything outside "timing" is deterministic in
// lock-step: two runs with the same inputs give identical JSON.

#include <atomic>
#include <filesystem>
#include <nlohmann/json_fwd.hpp>

#include "session.h"

namespace visnav::app {

struct DemoOptions {
  SimSessionOptions session;
  std::filesystem::path driveScript;  ///< empty = resources/scripts/default_drive.json
  double settleSeconds = 0.5;         ///< keep running after the script (dead-man stops it)
  /// Set from another thread (SIGINT): emergency stop and end the run within one cycle.
  const std::atomic<bool>* interrupted = nullptr;
};

/// Runs the demo to the end; throws on bad input (plugin, world, drive script).
nlohmann::json runDemo(const DemoOptions& options);

/// Human-readable summary of runDemo's JSON.
std::string demoSummary(const nlohmann::json& result);

}  // namespace visnav::app
