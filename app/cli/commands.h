#pragma once

#include <atomic>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "cli_args.h"

namespace visnav::cli {

int demoCommand(const std::vector<std::string>& args, const std::atomic<bool>& interrupted);
int benchCommand(const std::vector<std::string>& args);
/// mission --world office --demo docking: teach the route, run the mission; 0 arrived, 3 not.
int missionCommand(const std::vector<std::string>& args, const std::atomic<bool>& interrupted);
/// One servo scenario run (docs/servo-scenarios.md); 0 converged, 3 not converged.
int servoCommand(const std::vector<std::string>& args);
/// Gain tuning by (model-assisted) CMA-ES on a scenario's tuning starts (docs/cli.md).
int tuneCommand(const std::vector<std::string>& args);
/// record FOLDER: a corridor-centering run of the simulator to a recording (docs/recording.md).
int recordCommand(const std::vector<std::string>& args, const std::atomic<bool>& interrupted);
/// replay FOLDER: recompute the controller on a recording; 3 with --check when not reproduced,
/// 5 when the replay stopped on a fault (a damaged frame).
int replayCommand(const std::vector<std::string>& args);
int pluginsCommand(const std::vector<std::string>& args);
/// hardware check PROFILE (docs/hardware.md); 0 healthy, 5 a device faulted.
int hardwareCommand(const std::vector<std::string>& args, const std::atomic<bool>& interrupted);
/// calibrate mirror IMAGES... | hand-eye PAIRS (docs/calibration.md); 3 when refused.
int calibrateCommand(const std::vector<std::string>& args);
/// map list | export MAP --out FILE | import FILE [--name NAME] (docs/cli.md "map").
int mapCommand(const std::vector<std::string>& args);
/// viewgraph train: record runs, train and score the cost model (docs/viewgraph.md).
int viewgraphCommand(const std::vector<std::string>& args);
/// Write a file atomically (temporary file, then rename): whole or not at all.
void writeText(const std::string& file, const std::string& text);
/// writeText of the JSON, indented.
void writeJson(const std::string& file, const nlohmann::json& j);

}  // namespace visnav::cli
