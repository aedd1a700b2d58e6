#pragma once
// A recorded controller run and its replay (issue 9 "Recording and replay"): corridor centering
// (sec. 3.3.1, eq. 3.1) in the rendered simulator, through the engine and the device path,
// recorded to a folder (docs/recording.md); then the recording replayed as hardware with the
// same controller recomputing on the recorded inputs (open loop), and what it commanded compared
// with the recorded commands. With a changed gain the outputs change (it recomputes, it does
// not play back). `visnav-cli record / replay`, tests/recording and `bench hardware` use these.

#include <atomic>
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <vector>

#include "reactive_scenes.h"
#include "replay_comparison.h"
#include "replay_session.h"
#include "visnav/recording/replay_provider.h"

namespace visnav::bench {

struct CorridorRecordOptions {
  std::filesystem::path folder;  ///< must not exist or be empty
  ReactivePaths paths;           ///< default world, textures, a folder for the derived world
  double offset = 0.4;           ///< m to the left of the corridor's centre line at the start
  double seconds = 4.0;          ///< simulated time recorded
  std::uint64_t seed = 1;
  recording::RecorderOptions recorder;
  /// When set and true (e.g. by a SIGINT handler) the run ends at the next cycle; the recording
  /// is closed as at the end (manifest, index with its "end" line).
  const std::atomic<bool>* interrupt = nullptr;
};

/// Records the run; returns its summary (commands, frames, bytes, dropped frames, final true
/// lateral offset). Throws on a world, plugin or recording-folder error.
nlohmann::json recordCorridorRun(const CorridorRecordOptions& options);

struct CorridorReplayOptions : ReplayPlayback {
  /// Replace the recorded gains of eq. 3.1 (k_y, k_psi) for the replay.
  std::optional<double> lateralGain, headingGain;
};

/// One corridor-centering controller recomputing on a recording, not started: the replay
/// session with the layer added and its outputs collected (the GUI's replay panel runs two of
/// these side by side; replayCorridorRun one). `paused` starts the clock paused.
struct CorridorReplayRun {
  app::ReplaySession session;
  std::shared_ptr<ControllerOutputs> outputs;
  double lateralGain = 0, headingGain = 0;  ///< what the controller runs with
  /// The recording's run named corridor centering (its gains are the recorded ones); false for
  /// a recording that ran no controller (driven by hand): the defaults.
  bool recordedController = true;
};
CorridorReplayRun openCorridorReplay(const CorridorReplayOptions& options, bool paused = false);

struct CorridorReplayResult : ControllerReplayResult {
  double lateralGain = 0, headingGain = 0;  ///< what the replay ran with
};

/// Throws recording::RecordingError naming the file and line for a bad recording, and when
/// the manifest's run is not a corridor-centering run.
CorridorReplayResult replayCorridorRun(const CorridorReplayOptions& options);
nlohmann::json toJson(const CorridorReplayResult& result);

}  // namespace visnav::bench
