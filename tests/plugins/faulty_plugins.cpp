// Test plugins that misbehave on purpose; compiled once per behaviour with
// VISNAV_FAULT_MODE = 1 (device throws), 2 (device blocks past its deadline),
// 3 (wrong ABI version), 4 (factory throws), 5 (factory fails with a message),
// 6 (device returns a non-finite odometry).

#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "visnav/hardware/device_provider.h"
#include "visnav/hardware/plugin_abi.h"

namespace {

using visnav::hardware::Time;

class FaultyBase final : public visnav::hardware::MobileBase {
 public:
  std::string name() const override { return "faulty-base"; }
  void setTwist(const visnav::geometry::Twist2D&, Time) override {}
  visnav::hardware::Odometry readOdometry(Time t) override {
    ++reads_;
    if (reads_ > 5) {
      if (VISNAV_FAULT_MODE == 1) throw std::runtime_error("encoder bus error");
      if (VISNAV_FAULT_MODE == 2) std::this_thread::sleep_for(std::chrono::milliseconds(1500));
      if (VISNAV_FAULT_MODE == 6) {
        visnav::hardware::Odometry o;
        o.pose.x = std::nan("");
        return o;
      }
    }
    visnav::hardware::Odometry o;
    o.stamp = t;
    return o;
  }
  visnav::hardware::BaseLimits limits() const override { return {}; }

 private:
  int reads_ = 0;
};

class FaultyProvider final : public visnav::hardware::DeviceProvider {
 public:
  std::shared_ptr<visnav::hardware::MobileBase> mobileBase() override { return base_; }

 private:
  std::shared_ptr<FaultyBase> base_ = std::make_shared<FaultyBase>();
};

constexpr int kAbi = VISNAV_FAULT_MODE == 3 ? VISNAV_PLUGIN_ABI_VERSION + 41 : VISNAV_PLUGIN_ABI_VERSION;

}  // namespace

VISNAV_PLUGIN_EXPORT const VisNavPluginManifest* visnav_plugin_manifest(void) {
  static const VisNavPluginManifest m{kAbi, VISNAV_FAULT_NAME, "0.0.1", "base", "{}"};
  return &m;
}

VISNAV_PLUGIN_EXPORT visnav::hardware::DeviceProvider* visnav_plugin_create(const char*, char* error,
                                                                            std::size_t size) {
  if (VISNAV_FAULT_MODE == 4) throw std::runtime_error("cannot open /dev/ttyUSB7");
  if (VISNAV_FAULT_MODE == 5) {
    std::strncpy(error, "settings.port: no such device", size - 1);
    return nullptr;
  }
  return new FaultyProvider;
}

VISNAV_PLUGIN_EXPORT void visnav_plugin_destroy(visnav::hardware::DeviceProvider* p) { delete p; }
