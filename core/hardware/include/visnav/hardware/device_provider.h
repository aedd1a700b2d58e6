#pragma once
// What a hardware plugin hands the engine: its devices, and for a simulator the access the
// tests, benchmarks and the 3D view need. Controllers never get a DeviceProvider.

#include <memory>
#include <vector>

#include "visnav/hardware/devices.h"

namespace visnav::sim {
class Simulation;  // defined in core/sim; only the engine, tests and benchmarks include it
}

namespace visnav::hardware {

class DeviceProvider {
 public:
  virtual ~DeviceProvider() = default;
  virtual std::shared_ptr<MobileBase> mobileBase() { return nullptr; }
  virtual std::shared_ptr<PanTilt> panTilt() { return nullptr; }
  /// Cameras by convention named "pantilt" (perspective) and "omni".
  virtual std::vector<std::shared_ptr<Camera>> cameras() { return {}; }
  /// The simulator behind the devices, or nullptr for real hardware.
  virtual sim::Simulation* simulation() { return nullptr; }
};

}  // namespace visnav::hardware
