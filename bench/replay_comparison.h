#pragma once
// A recorded controller run replayed and compared with its recording (issue 9, docs/recording.md):
// the replay session runs to the recording's end while every navigation decision (the winning
// layer and its command before the safety stage) is compared with the recorded telemetry line
// of the same time, and afterwards the commands the devices got with the recorded commands.
// Shared by the corridor-centering and the docking replays.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "replay_session.h"
#include "visnav/recording/replay_provider.h"

namespace visnav::bench {

/// Which recording plays back and how (both controllers' replays).
struct ReplayPlayback {
  std::filesystem::path folder;
  std::optional<double> speed;             ///< nullopt = lock-step at full speed
  std::optional<double> seekSeconds;       ///< start here (recorded clock time)
  std::optional<hardware::Time> seekTime;  ///< the same, exact (overrides seekSeconds)
};

/// The replay session's folder, speed and seek for `playback`; `paused` starts its clock paused.
app::ReplaySessionOptions replaySessionOptions(const ReplayPlayback& playback, bool paused);

struct ControllerReplayResult {
  recording::CommandComparison commands;
  /// Controller outputs compared step by step with the recorded telemetry lines.
  std::size_t steps = 0, layerMismatches = 0;
  double maxAbsOutputV = 0, maxAbsOutputOmega = 0;
  double maxAbsOutputPan = 0, maxAbsOutputTilt = 0;  ///< gaze targets, where a layer drives them
  std::uint64_t cycles = 0, framesReplayed = 0;
  double startSeconds = 0, wallSeconds = 0, framesPerSecond = 0;
  std::string stopReason;
  /// Reproduced: every command and controller output within `tolerance` of the recording, the
  /// same winning layers.
  bool reproduced(double tolerance = 1e-9) const;
};

/// The controller's outputs of a replay, one per navigation step (the winner and its command,
/// before the safety stage), appended by the engine thread; snapshot() from any thread.
class ControllerOutputs {
 public:
  void add(recording::TelemetryLine line);
  std::vector<recording::TelemetryLine> snapshot() const;

 private:
  mutable std::mutex mutex_;
  std::vector<recording::TelemetryLine> lines_;
};

/// Adds a task collecting every new navigation decision into `outputs`.
void collectOutputs(engine::Engine& engine, std::shared_ptr<ControllerOutputs> outputs);

/// Runs the session (its controllers added, not started) to its end and compares.
ControllerReplayResult runReplayComparison(app::ReplaySession& session);

/// The comparison's JSON fields (docs/cli.md `replay --json`).
void addComparisonJson(const ControllerReplayResult& result, nlohmann::json& out);

}  // namespace visnav::bench
