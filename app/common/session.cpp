#include "session.h"

#include <nlohmann/json.hpp>

#include "app_paths.h"
#include "visnav/hardware/plugin_registry.h"
#include "visnav/recording/recording_devices.h"
#include "visnav/sim/render_backend.h"
#include "visnav/sim/simulation.h"

namespace visnav::app {

SimSession openSimSession(const SimSessionOptions& options) {
  nlohmann::json settings;
  settings["world"] = (options.world.empty() ? defaultWorldFile() : options.world).string();
  settings["seed"] = options.seed;
  settings["render"] = options.render;
  auto registry = hardware::PluginRegistry::withDefaultPath();
  auto provider = registry.create("sim-osg", settings.dump());

  SimSession session;
  for (const auto& p : registry.discover())
    if (p.name == "sim-osg") session.pluginFile = p.file.string();
  const hardware::ProviderHandle pluginLife = provider;
  auto devices = engine::DeviceSet::fromProvider(std::move(provider));
  if (devices.simulation && devices.simulation->renderer()) {
    // The renderer is plugin code and may outlive the engine (which owns the provider, whose
    // deleter unloads the plugin): it holds the provider, so the plugin stays loaded until the
    // renderer itself is gone (pair members are destroyed second first).
    auto holder =
        std::make_shared<std::pair<hardware::ProviderHandle, std::shared_ptr<sim::RenderBackend>>>(
            pluginLife, devices.simulation->renderer());
    session.renderer = std::shared_ptr<sim::RenderBackend>(holder, holder->second.get());
    session.renderPlatform = session.renderer->platform();
  }
  session.simulation = devices.simulation;
  if (!options.recordTo.empty()) {
    auto manifest = recording::describeDevices(devices.base, devices.panTilt, devices.cameras);
    manifest.simulatedClock = !options.realtime;
    manifest.period = options.engine.period;
    manifest.runJson = options.recordRun;
    auto rec = std::make_shared<recording::Recorder>(options.recordTo, manifest, options.recorder);
    devices.base = recording::recordTo(devices.base, rec);
    devices.panTilt = recording::recordTo(devices.panTilt, rec);
    for (auto& camera : devices.cameras) camera = recording::recordTo(camera, rec);
    session.recorder = std::move(rec);
  } else {
    session.recordSwitch = std::make_shared<recording::RecordingSwitch>(
        recording::describeDevices(devices.base, devices.panTilt, devices.cameras),
        !options.realtime, options.engine.period);
    devices.base = recording::recordThrough(devices.base, session.recordSwitch);
    devices.panTilt = recording::recordThrough(devices.panTilt, session.recordSwitch);
    for (auto& camera : devices.cameras)
      camera = recording::recordThrough(camera, session.recordSwitch);
  }
  auto perception = perceptionConfigFor(devices);
  perception.motionPeriod = options.perceptionPeriod;
  perception.featurePeriod = options.featurePeriod;
  std::shared_ptr<hardware::Clock> clock;
  if (options.realtime)
    clock = std::make_shared<hardware::WallClock>();
  else
    clock = std::make_shared<hardware::SimulatedClock>();
  std::vector<teach::TeachCamera> cameras;
  for (const auto& camera : devices.cameras) cameras.push_back(teach::describeCamera(*camera));
  session.engine = std::make_unique<engine::Engine>(options.engine, clock, std::move(devices));
  session.perception = std::make_shared<PerceptionControl>(options.perception);
  addPerceptionTasks(*session.engine, perception, session.perception);
  if (!options.teachDatabase.empty()) {
    session.teach = std::make_shared<teach::TeachSession>(
        options.openTeachDatabase ? options.openTeachDatabase(options.teachDatabase)
                                  : store::Database::open(options.teachDatabase),
        std::move(cameras), options.teach);
    teach::TeachSession::addTask(session.teach, *session.engine);
  }
  return session;
}

}  // namespace visnav::app
