#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "visnav/hardware/device_provider.h"
#include "visnav/hardware/plugin_registry.h"

namespace visnav::engine {

/// The devices the engine owns for a run. `providers` is declared first so it is destroyed
/// last: the devices' code lives in the plugins, which must stay loaded until they are gone.
struct DeviceSet {
  std::vector<hardware::ProviderHandle> providers;
  std::shared_ptr<hardware::MobileBase> base;
  std::shared_ptr<hardware::PanTilt> panTilt;
  std::vector<std::shared_ptr<hardware::Camera>> cameras;
  /// The simulator behind the devices (ground truth for telemetry), nullptr on real hardware.
  sim::Simulation* simulation = nullptr;

  /// Every device of one provider.
  static DeviceSet fromProvider(hardware::ProviderHandle provider);

  /// One provider of a hardware profile and the roles taken from it ("base", "pantilt",
  /// "camera:<name>"; nullopt = everything it offers).
  struct Part {
    std::string label;  ///< for messages, e.g. "devices[0] (opencv-camera)"
    hardware::ProviderHandle provider;
    std::optional<std::vector<std::string>> roles;
  };
  /// Combine several providers. Throws hardware::ProfileError when a named role is not offered
  /// by its provider, or when two providers offer the same role and neither names it.
  static DeviceSet fromParts(std::vector<Part> parts);
};

}  // namespace visnav::engine
