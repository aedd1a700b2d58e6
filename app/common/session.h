#pragma once
// A simulator session: the sim-osg plugin loaded through the plugin registry (the same path
// real hardware takes), its devices handed to an Engine on a lock-step or wall clock.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "perception_task.h"
#include "visnav/engine/engine.h"
#include "visnav/recording/recorder.h"
#include "visnav/recording/recording_switch.h"
#include "visnav/sim/render_backend.h"
#include "visnav/teach/teach_session.h"

namespace visnav::sim {
class Simulation;
}

namespace visnav::app {

struct SimSessionOptions {
  std::filesystem::path world;  ///< empty = the default world
  std::uint64_t seed = 1;
  bool render = true;
  bool realtime = false;  ///< wall clock instead of lock-step
  engine::EngineConfig engine;
  /// The perception tasks (perception_task.h) are registered with these periods; they run only
  /// while SimSession::perception->needed().
  hardware::Duration perceptionPeriod = std::chrono::milliseconds(100);
  hardware::Duration featurePeriod = std::chrono::milliseconds(500);
  vision::PerceptionSettings perception;
  /// Non-empty: teach mode on this database (its own writer connection; TeachSession).
  std::filesystem::path teachDatabase;
  /// Opens that writer connection (default store::Database::open); a caller may bring its own
  /// settings, e.g. a size limit (PRAGMA max_page_count) where a disk quota applies.
  std::function<store::Database(const std::filesystem::path&)> openTeachDatabase;
  teach::TeachSettings teach;
  /// Non-empty: record the run to this folder (docs/recording.md; a non-empty folder is
  /// refused); `recordRun` is the manifest's "run" object (JSON text: what runs, its gains).
  std::filesystem::path recordTo;
  std::string recordRun = "{}";
  recording::RecorderOptions recorder;
};

struct SimSession {
  std::string pluginFile;
  std::string renderPlatform;                    ///< empty when not rendering
  std::shared_ptr<sim::RenderBackend> renderer;  ///< for timing and the 3D view; may be null
  /// The simulator inside the engine's devices, for tests and benchmarks that read ground truth
  /// through its SimulatorOracle; valid while `engine` lives. Controllers never get it.
  sim::Simulation* simulation = nullptr;
  std::unique_ptr<engine::Engine> engine;
  /// Switch and settings of the engine's perception tasks (off until someone requires it).
  std::shared_ptr<PerceptionControl> perception;
  /// Teach mode, its task added to `engine` (null without SimSessionOptions::teachDatabase).
  /// Destroy it after the engine has stopped.
  std::shared_ptr<teach::TeachSession> teach;
  /// The recorder when SimSessionOptions::recordTo is set: every device call of the engine is
  /// recorded; close() it after the engine has stopped.
  std::shared_ptr<recording::Recorder> recorder;
  /// Without recordTo: every device records through this while it is on (the GUI's Record
  /// button, docs/recording.md).
  std::shared_ptr<recording::RecordingSwitch> recordSwitch;
};

/// Throws hardware::PluginError (plugin missing, ABI, world file errors) with a clear message,
/// store::StoreError when the teach database cannot be opened, recording::RecordingError when
/// the recording folder is not empty.
SimSession openSimSession(const SimSessionOptions& options);

}  // namespace visnav::app
