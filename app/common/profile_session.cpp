#include "profile_session.h"

#include "visnav/hardware/plugin_registry.h"

namespace visnav::app {

ProfileSession openProfileSession(const std::filesystem::path& profileFile,
                                  engine::EngineConfig config,
                                  const std::filesystem::path& teachDatabase) {
  ProfileSession session;
  session.profile = hardware::loadHardwareProfile(profileFile);
  auto registry = hardware::PluginRegistry::withDefaultPath();
  std::vector<engine::DeviceSet::Part> parts;
  for (std::size_t i = 0; i < session.profile.devices.size(); ++i) {
    const auto& entry = session.profile.devices[i];
    const std::string label =
        profileFile.string() + ": devices[" + std::to_string(i) + "] (" + entry.plugin + ")";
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
