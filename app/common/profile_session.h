#pragma once
// A session on the devices a hardware profile names (docs/hardware.md): each entry's plugin
// loaded through the registry with its settings, the roles combined into one DeviceSet, the
// engine on the wall clock (real hardware has no lock-step).

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "perception_task.h"
#include "visnav/engine/engine.h"
#include "visnav/hardware/hardware_profile.h"
#include "visnav/recording/recording_switch.h"
#include "visnav/teach/teach_session.h"

namespace visnav::app {

struct ProfileSession {
  hardware::HardwareProfile profile;
  std::vector<std::string> roles;  ///< what the engine got: "base", "camera:pantilt", ...
  std::unique_ptr<engine::Engine> engine;
  /// The same perception tasks as a simulator session (off until someone requires them).
  std::shared_ptr<PerceptionControl> perception;
  /// Teach mode (null without a teach database). Destroy it after the engine has stopped.
  std::shared_ptr<teach::TeachSession> teach;
  /// Every device records through this while it is on (the GUI's Record button).
  std::shared_ptr<recording::RecordingSwitch> recordSwitch;
};

/// Throws hardware::ProfileError / hardware::PluginError naming the profile entry and the
/// plugin when an entry cannot be opened; devices opened before the failure are closed again.
/// A non-empty teachDatabase turns teach mode on, as SimSessionOptions::teachDatabase does.
ProfileSession openProfileSession(const std::filesystem::path& profileFile,
                                  engine::EngineConfig config,
                                  const std::filesystem::path& teachDatabase = {});
/// The same for a profile already read (resolveHardwareProfile); `origin` (its file) names it
/// in errors.
ProfileSession openProfileSession(hardware::HardwareProfile profile, const std::string& origin,
                                  engine::EngineConfig config,
                                  const std::filesystem::path& teachDatabase = {});

}  // namespace visnav::app
