#pragma once
// A recorded docking run and its replay (issue 9 "Recording and replay"): the final docking leg
// with homing controller (a) on the station's four markers (sec. 4.4.1, table 4.1, gaze control
// of eq. 4.7-4.8) in the rendered simulator, recorded to a folder (docs/recording.md); the
// manifest's run holds everything the controller needs besides the images and the joints (the
// template, the reference view's markers on the virtual plane, the controller's and the
// behaviour's settings), so the replay rebuilds it from the recording alone, recomputes on the
// recorded frames and joints (open loop) and compares with what was recorded. Changed settings
// (`--set k1=0.45`) change the outputs: it recomputes, it does not play back.

#include <atomic>
#include <filesystem>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>

#include "replay_comparison.h"
#include "visnav/navigation/docking_jacobian_controller.h"
#include "visnav/recording/recorder.h"

namespace visnav::bench {

inline constexpr const char* kDockingController = "docking homing (a)";

struct DockingRecordOptions {
  std::filesystem::path folder;     ///< must not exist or be empty
  std::filesystem::path worldFile;  ///< a world with a docking station
  std::filesystem::path workDir;    ///< for the start's world file
  std::uint64_t seed = 1;
  double back = 1.0;        ///< m behind the docking pose
  double lateral = 0.1;     ///< m, along the station's x axis
  double headingDeg = 5.0;  ///< relative to the docking heading
  double seconds = 40.0;    ///< simulated time at most (the leg ends when docked)
  recording::RecorderOptions recorder;
  const std::atomic<bool>* interrupt = nullptr;  ///< true: end at the next step, close
};

/// Records the leg; returns its summary (outcome, true errors at the end, bytes, frames).
/// Throws on a world, plugin or recording-folder error.
nlohmann::json recordDockingRun(const DockingRecordOptions& options);

struct DockingReplayOptions : ReplayPlayback {
  /// Replace recorded controller settings by name (the manifest's run.controller_settings,
  /// e.g. "k1", "k_bearing"); an unknown name is refused, naming the known ones.
  std::map<std::string, double> set;
};

/// The docking controller recomputing on a recording, not started: the replay session with the
/// behaviour added and its outputs collected (the GUI's replay panel runs two side by side;
/// replayDockingRun one). `paused` starts the clock paused. Throws as replayDockingRun.
struct DockingReplayRun {
  app::ReplaySession session;
  std::shared_ptr<ControllerOutputs> outputs;
  navigation::JacobianHomingSettings controller;  ///< what it runs with
};
DockingReplayRun openDockingReplay(const DockingReplayOptions& options, bool paused = false);

struct DockingReplayResult : ControllerReplayResult {
  navigation::JacobianHomingSettings controller;  ///< what the replay ran with
};

/// True when the recording's manifest names the docking controller (cheap: the manifest only).
bool isDockingRecording(const std::filesystem::path& folder);

/// Throws recording::RecordingError naming the file (and line, field) for a bad recording, a
/// run that is not a docking run, or a setting that is not the controller's.
DockingReplayResult replayDockingRun(const DockingReplayOptions& options);
nlohmann::json toJson(const DockingReplayResult& result);

}  // namespace visnav::bench
