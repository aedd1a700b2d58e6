#pragma once
// A replay session (issue 9, docs/recording.md): a recording as hardware — the ReplayProvider's
// devices handed to an Engine on a ReplayClock, with the perception tasks registered as in a
// simulator session. The caller adds its controllers (they recompute on the recorded inputs:
// open loop), starts the engine and compares what it commanded with the recording.

#include <filesystem>
#include <memory>
#include <optional>

#include "perception_task.h"
#include "visnav/engine/engine.h"
#include "visnav/recording/replay_clock.h"
#include "visnav/recording/replay_provider.h"

namespace visnav::app {

struct ReplaySessionOptions {
  std::filesystem::path folder;
  /// nullopt = lock-step (deterministic, as fast as the controllers run); else 0.25-8 x the
  /// recorded pace on the wall clock.
  std::optional<double> speed;
  /// Start here (clock time; snapped to the newest recorded odometry sample at or before it);
  /// nullopt = the recording's start.
  std::optional<hardware::Time> seek;
  /// Start with the clock paused at the start (play / step release it).
  bool paused = false;
  /// The engine's settings; period 0 = the manifest's; stopAfter unset = the recording's end.
  engine::EngineConfig engine;
  hardware::Duration perceptionPeriod = std::chrono::milliseconds(100);
  hardware::Duration featurePeriod = std::chrono::milliseconds(500);
  vision::PerceptionSettings perception;
};

struct ReplaySession {
  std::shared_ptr<const recording::Recording> recording;
  std::shared_ptr<recording::ReplayProvider> provider;
  std::shared_ptr<recording::ReplayClock> clock;
  hardware::Time start{0};  ///< where the replay starts (after the seek)
  std::unique_ptr<engine::Engine> engine;
  std::shared_ptr<PerceptionControl> perception;

  /// Release a paused clock and stop the engine.
  void stop();
};

/// Throws recording::RecordingError naming the file and line for a bad recording,
/// std::invalid_argument for a speed outside 0.25-8.
ReplaySession openReplaySession(const ReplaySessionOptions& options);

}  // namespace visnav::app
