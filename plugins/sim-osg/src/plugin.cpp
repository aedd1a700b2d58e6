// sim-osg plugin entry points (core/hardware/plugin_abi.h).
// Settings: {"world": "<world file>", "seed": 1, "render": true}

#include <cstring>
#include <nlohmann/json.hpp>

#include "osg_render_service.h"
#include "sim_devices.h"
#include "visnav/hardware/device_provider.h"
#include "visnav/hardware/plugin_abi.h"
#include "visnav/sim/world_loader.h"

namespace visnav::simosg {
namespace {

class SimProvider final : public hardware::DeviceProvider {
 public:
  SimProvider(const sim::World& world, std::uint64_t seed, bool render)
      : sim_(std::make_shared<sim::Simulation>(world, seed)) {
    base_ = std::make_shared<SimMobileBase>(sim_);
    panTilt_ = std::make_shared<SimPanTilt>(sim_);
    if (render) {
      std::shared_ptr<sim::RenderBackend> renderer = createOsgRenderService(world);
      sim_->setRenderer(renderer);
      cameras_.push_back(std::make_shared<SimCamera>(sim_, renderer, hardware::CameraKind::Perspective));
      cameras_.push_back(std::make_shared<SimCamera>(sim_, renderer, hardware::CameraKind::Omnidirectional));
      // The first frame of each camera compiles the scene and uploads textures (hundreds of
      // ms); do it here so no engine cycle waits for it past a device deadline.
      renderer->renderPerspective(sim_->perspectiveCameraPose(hardware::Time(0)), world.robot.perspective);
      renderer->renderOmni(sim_->omniViewpointPose(hardware::Time(0)), world.robot.omni);
    }
  }
  std::shared_ptr<hardware::MobileBase> mobileBase() override { return base_; }
  std::shared_ptr<hardware::PanTilt> panTilt() override { return panTilt_; }
  std::vector<std::shared_ptr<hardware::Camera>> cameras() override { return cameras_; }
  sim::Simulation* simulation() override { return sim_.get(); }

 private:
  std::shared_ptr<sim::Simulation> sim_;
  std::shared_ptr<hardware::MobileBase> base_;
  std::shared_ptr<hardware::PanTilt> panTilt_;
  std::vector<std::shared_ptr<hardware::Camera>> cameras_;
};

void writeError(char* error, std::size_t size, const std::string& msg) {
  if (!error || size == 0) return;
  std::strncpy(error, msg.c_str(), size - 1);
  error[size - 1] = '\0';
}

constexpr const char* kSchema = R"json({
  "world": {"type": "string", "description": "world file (docs/world-format.md)", "required": true},
  "seed": {"type": "integer", "default": 1, "description": "seed of every random number"},
  "render": {"type": "boolean", "default": true, "description": "render the cameras (false: kinematics only)"}
})json";

}  // namespace
}  // namespace visnav::simosg

VISNAV_PLUGIN_EXPORT const VisNavPluginManifest* visnav_plugin_manifest(void) {
  static const VisNavPluginManifest manifest{VISNAV_PLUGIN_ABI_VERSION, "sim-osg", "0.1.0",
                                             "base,pantilt,camera:pantilt,camera:omni,simulation",
                                             visnav::simosg::kSchema};
  return &manifest;
}

VISNAV_PLUGIN_EXPORT visnav::hardware::DeviceProvider* visnav_plugin_create(const char* settingsJson,
                                                                            char* error,
                                                                            std::size_t errorSize) {
  using visnav::simosg::writeError;
  try {
    const auto settings = nlohmann::json::parse(settingsJson ? settingsJson : "{}");
    if (!settings.is_object()) throw std::runtime_error("settings: expected a JSON object");
    for (const auto& [key, value] : settings.items()) {
      if (key != "world" && key != "seed" && key != "render")
        throw std::runtime_error("settings." + key + ": unknown setting");
    }
    if (!settings.contains("world") || !settings["world"].is_string())
      throw std::runtime_error("settings.world: expected the path of a world file");
    const auto seed = settings.value("seed", std::uint64_t{1});
    const bool render = settings.value("render", true);
    const auto world = visnav::sim::loadWorld(settings["world"].get<std::string>());
    return new visnav::simosg::SimProvider(world, seed, render);
  } catch (const std::exception& e) {
    writeError(error, errorSize, e.what());
  } catch (...) {
    writeError(error, errorSize, "unknown error");
  }
  return nullptr;
}

VISNAV_PLUGIN_EXPORT void visnav_plugin_destroy(visnav::hardware::DeviceProvider* provider) {
  delete provider;
}
