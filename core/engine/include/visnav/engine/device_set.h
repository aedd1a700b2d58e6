#pragma once

#include <memory>
#include <vector>

#include "visnav/hardware/device_provider.h"
#include "visnav/hardware/plugin_registry.h"

namespace visnav::engine {

/// The devices the engine owns for a run. `provider` is declared first so it is destroyed
/// last: the devices' code lives in the plugin, which must stay loaded until they are gone.
struct DeviceSet {
  hardware::ProviderHandle provider;
  std::shared_ptr<hardware::MobileBase> base;
  std::shared_ptr<hardware::PanTilt> panTilt;
  std::vector<std::shared_ptr<hardware::Camera>> cameras;
  /// The simulator behind the devices (ground truth for telemetry), nullptr on real hardware.
  sim::Simulation* simulation = nullptr;

  static DeviceSet fromProvider(hardware::ProviderHandle provider);
};

}  // namespace visnav::engine
