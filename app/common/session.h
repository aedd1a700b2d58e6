#pragma once
// A simulator session: the sim-osg plugin loaded through the plugin registry (the same path
// real hardware takes), its devices handed to an Engine on a lock-step or wall clock.

#include <filesystem>
#include <memory>
#include <string>

#include "visnav/engine/engine.h"
#include "visnav/sim/render_backend.h"
#include "visnav/teach/teach_session.h"

namespace visnav::app {

struct SimSessionOptions {
  std::filesystem::path world;  ///< empty = the default world
  std::uint64_t seed = 1;
  bool render = true;
  bool realtime = false;  ///< wall clock instead of lock-step
  engine::EngineConfig engine;
  /// Non-empty: teach mode on this database (its own writer connection; TeachSession).
  std::filesystem::path teachDatabase;
  teach::TeachSettings teach;
};

struct SimSession {
  std::string pluginFile;
  std::string renderPlatform;                    ///< empty when not rendering
  std::shared_ptr<sim::RenderBackend> renderer;  ///< for timing and the 3D view; may be null
  std::unique_ptr<engine::Engine> engine;
  /// Teach mode, its task added to `engine` (null without SimSessionOptions::teachDatabase).
  /// Destroy it after the engine has stopped.
  std::shared_ptr<teach::TeachSession> teach;
};

/// Throws hardware::PluginError (plugin missing, ABI, world file errors) with a clear message,
/// store::StoreError when the teach database cannot be opened.
SimSession openSimSession(const SimSessionOptions& options);

}  // namespace visnav::app
