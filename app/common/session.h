#pragma once
// A simulator session: the sim-osg plugin loaded through the plugin registry (the same path
// real hardware takes), its devices handed to an Engine on a lock-step or wall clock.

#include <filesystem>
#include <memory>
#include <string>

#include "visnav/engine/engine.h"
#include "visnav/sim/render_backend.h"

namespace visnav::app {

struct SimSessionOptions {
  std::filesystem::path world;  ///< empty = the default world
  std::uint64_t seed = 1;
  bool render = true;
  bool realtime = false;  ///< wall clock instead of lock-step
  engine::EngineConfig engine;
};

struct SimSession {
  std::string pluginFile;
  std::string renderPlatform;  ///< empty when not rendering
  std::shared_ptr<sim::RenderBackend> renderer;  ///< for timing and the 3D view; may be null
  std::unique_ptr<engine::Engine> engine;
};

/// Throws hardware::PluginError (plugin missing, ABI, world file errors) with a clear message.
SimSession openSimSession(const SimSessionOptions& options);

}  // namespace visnav::app
