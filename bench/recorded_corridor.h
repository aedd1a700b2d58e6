#pragma once
// A recorded controller run and its replay (issue 9 "Recording and replay"): corridor centering
// (sec. 3.3.1, eq. 3.1) in the rendered simulator, through the engine and the device path,
// recorded to a folder (docs/recording.md); then the recording replayed as hardware with the
// same controller recomputing on the recorded inputs (open loop), and what it commanded compared
// with the recorded commands. With a changed gain the outputs change (it recomputes, it does
// not play back). `visnav-cli record / replay`, tests/recording and `bench hardware` use these.

#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <optional>

#include "reactive_scenes.h"
#include "visnav/recording/replay_provider.h"

namespace visnav::bench {

struct CorridorRecordOptions {
  std::filesystem::path folder;  ///< must not exist or be empty
  ReactivePaths paths;           ///< default world, textures, a folder for the derived world
  double offset = 0.4;           ///< m to the left of the corridor's centre line at the start
  double seconds = 4.0;          ///< simulated time recorded
  std::uint64_t seed = 1;
  recording::RecorderOptions recorder;
};

/// Records the run; returns its summary (commands, frames, bytes, dropped frames, final true
/// lateral offset). Throws on a world, plugin or recording-folder error.
nlohmann::json recordCorridorRun(const CorridorRecordOptions& options);

struct CorridorReplayOptions {
  std::filesystem::path folder;
  std::optional<double> speed;        ///< nullopt = lock-step at full speed
  std::optional<double> seekSeconds;  ///< start here (recorded clock time)
  /// Replace the recorded gains of eq. 3.1 (k_y, k_psi) for the replay.
  std::optional<double> lateralGain, headingGain;
};

struct CorridorReplayResult {
  recording::CommandComparison commands;
  /// Controller outputs (the telemetry lines: the winning layer's command before the safety
  /// stage) compared step by step with the recorded ones.
  std::size_t steps = 0, layerMismatches = 0;
  double maxAbsOutputV = 0, maxAbsOutputOmega = 0;
  std::uint64_t cycles = 0, framesReplayed = 0;
  double startSeconds = 0, wallSeconds = 0, framesPerSecond = 0;
  std::string stopReason;
  double lateralGain = 0, headingGain = 0;  ///< what the replay ran with
};

/// Throws recording::RecordingError naming the file and line for a bad recording, and when
/// the manifest's run is not a corridor-centering run.
CorridorReplayResult replayCorridorRun(const CorridorReplayOptions& options);
nlohmann::json toJson(const CorridorReplayResult& result);

}  // namespace visnav::bench
