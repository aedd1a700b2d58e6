#include "profile_session.h"

#include "visnav/hardware/plugin_registry.h"
#include "visnav/recording/recording_devices.h"

namespace visnav::app {

ProfileSession openProfileSession(const std::filesystem::path& profileFile,
                                  engine::EngineConfig config,
                                  const std::filesystem::path& teachDatabase) {
  return openProfileSession(hardware::loadHardwareProfile(profileFile), profileFile.string(),
                            config, teachDatabase);
}

ProfileSession openProfileSession(hardware::HardwareProfile profile, const std::string& origin,
                                  engine::EngineConfig config,
                                  const std::filesystem::path& teachDatabase) {
  ProfileSession session;
  session.profile = std::move(profile);
  auto registry = hardware::PluginRegistry::withDefaultPath();
  std::vector<engine::DeviceSet::Part> parts;
  for (std::size_t i = 0; i < session.profile.devices.size(); ++i) {
    const auto& entry = session.profile.devices[i];
    const std::string label =
        origin + ": devices[" + std::to_string(i) + "] (" + entry.plugin + ")";
    try {
      parts.push_back({label, registry.create(entry.plugin, entry.settingsJson), entry.provides});
    } catch (const hardware::PluginError& e) {
      throw hardware::ProfileError(label + ": " + e.what());
    }
  }
  auto devices = engine::DeviceSet::fromParts(std::move(parts));
  if (devices.base) session.roles.push_back("base");
  if (devices.panTilt) session.roles.push_back("pantilt");
  for (const auto& c : devices.cameras) session.roles.push_back("camera:" + c->name());
  session.recordSwitch = std::make_shared<recording::RecordingSwitch>(
      recording::describeDevices(devices.base, devices.panTilt, devices.cameras), false,
      config.period);
  devices.base = recording::recordThrough(devices.base, session.recordSwitch);
  devices.panTilt = recording::recordThrough(devices.panTilt, session.recordSwitch);
  for (auto& camera : devices.cameras)
    camera = recording::recordThrough(camera, session.recordSwitch);
  const auto perception = perceptionConfigFor(devices);
  std::vector<teach::TeachCamera> cameras;
  for (const auto& camera : devices.cameras) cameras.push_back(teach::describeCamera(*camera));
  session.engine = std::make_unique<engine::Engine>(config, std::make_shared<hardware::WallClock>(),
                                                    std::move(devices));
  session.perception = std::make_shared<PerceptionControl>(vision::PerceptionSettings{});
  addPerceptionTasks(*session.engine, perception, session.perception);
  if (!teachDatabase.empty()) {
    session.teach = std::make_shared<teach::TeachSession>(
        store::Database::open(teachDatabase), std::move(cameras), teach::TeachSettings{});
    teach::TeachSession::addTask(session.teach, *session.engine);
  }
  return session;
}

}  // namespace visnav::app
