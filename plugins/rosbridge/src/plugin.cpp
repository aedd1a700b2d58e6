// rosbridge plugin entry points (core/hardware/plugin_abi.h): a robot running ROS 1 or ROS 2
// with rosbridge_suite, over its websocket JSON protocol (docs/hardware.md, "rosbridge").
// One instance = one robot (one server): its base, pan-tilt and cameras, as the settings name.

#include <cstring>
#include <stdexcept>
#include <thread>

#include "rosbridge_devices.h"
#include "rosbridge_settings.h"
#include "visnav/hardware/device_provider.h"
#include "visnav/hardware/plugin_abi.h"
#include "websocket_link.h"

namespace visnav::rosbridge {
namespace {

class RosbridgeProvider final : public hardware::DeviceProvider {
 public:
  explicit RosbridgeProvider(RosbridgeSettings settings)
      : inbox_(std::make_shared<RobotInbox>(std::move(settings))),
        link_(std::make_shared<WebSocketLink>(inbox_, publications(inbox_->settings()))) {
    waitForData();
    const auto& s = inbox_->settings();
    if (s.base) base_ = std::make_shared<RosBase>(inbox_, link_);
    if (s.panTilt) panTilt_ = std::make_shared<RosPanTilt>(inbox_, link_);
    for (std::size_t i = 0; i < s.cameras.size(); ++i)
      cameras_.push_back(std::make_shared<RosCamera>(inbox_, link_, i));
  }
  std::shared_ptr<hardware::MobileBase> mobileBase() override { return base_; }
  std::shared_ptr<hardware::PanTilt> panTilt() override { return panTilt_; }
  std::vector<std::shared_ptr<hardware::Camera>> cameras() override { return cameras_; }

 private:
  /// The connection and a first message of every stream, within connect_timeout_ms.
  void waitForData() {
    const auto& s = inbox_->settings();
    const auto until = std::chrono::steady_clock::now() +
                       std::chrono::duration<double, std::milli>(s.connectTimeoutMs);
    auto missing = [&]() -> std::string {
      if (!link_->connected()) return "no connection (" + link_->downReason() + ")";
      if (s.base && !inbox_->odometry()) return "no odometry on " + s.base->odometryTopic;
      if (s.panTilt && !inbox_->panTilt())
        return "no joint states of " + s.panTilt->panJoint + " and " + s.panTilt->tiltJoint +
               " on " + s.panTilt->jointStatesTopic;
      for (std::size_t i = 0; i < s.cameras.size(); ++i)
        if (!inbox_->image(i)) return "no image on " + s.cameras[i].topic;
      return "";
    };
    std::string what;
    while (!(what = missing()).empty()) {
      if (std::chrono::steady_clock::now() > until) {
        std::string topic = s.base ? s.base->odometryTopic : "";
        for (const auto& sub : inbox_->subscriptions())
          if (what.find(sub.topic) != std::string::npos) topic = sub.topic;
        const auto problem = topic.empty() ? "" : inbox_->problem(topic);
        throw std::runtime_error("rosbridge " + s.url + ": " + what + " within " +
                                 std::to_string(static_cast<int>(s.connectTimeoutMs)) +
                                 " ms (settings.connect_timeout_ms)" +
                                 (problem.empty() ? "" : "; last problem: " + problem));
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }

  std::shared_ptr<RobotInbox> inbox_;
  std::shared_ptr<WebSocketLink> link_;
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
  "url": {"type": "string", "required": true, "description": "rosbridge server, ws://robot:9090"},
  "ros_version": {"type": "integer", "enum": [1, 2], "default": 2},
  "stamps": {"type": "string", "enum": ["header", "arrival"], "default": "header", "description": "sample times from the message headers (synchronised clocks) or the arrival"},
  "max_latency_ms": {"type": "number", "default": 500},
  "connect_timeout_ms": {"type": "number", "default": 5000},
  "reconnect_min_ms": {"type": "number", "default": 100}, "reconnect_max_ms": {"type": "number", "default": 2000},
  "base": {"type": "object", "description": "odometry_topic (/odom), odom_frame (odom), base_frame (base_link), cmd_vel_topic (/cmd_vel), odometry_throttle_ms (0), cmd_rate_hz (20), silence_ms (100), robot_cmd_timeout_s (required), max_v, max_omega"},
  "pantilt": {"type": "object", "description": "joint_states_topic (/joint_states), pan_joint, tilt_joint, command (velocity_array | joint_state | servo_twist), command_topic, servo_frame, cmd_rate_hz (20), silence_ms (200), robot_cmd_timeout_s (required)"},
  "cameras": {"type": "array", "description": "[{name, topic, type (compressed | raw), frame_id, throttle_ms, stale_ms (500), kind (perspective | omni), calibration, mirror {size, h, min_elevation_deg, max_elevation_deg, centre: [x, y] in the published frame (crops a size square around it)}}]"}
})json";

}  // namespace
}  // namespace visnav::rosbridge

VISNAV_PLUGIN_EXPORT const VisNavPluginManifest* visnav_plugin_manifest(void) {
  static const VisNavPluginManifest manifest{VISNAV_PLUGIN_ABI_VERSION, "rosbridge", "0.1.0",
                                             "base,pantilt,camera", visnav::rosbridge::kSchema};
  return &manifest;
}

VISNAV_PLUGIN_EXPORT visnav::hardware::DeviceProvider* visnav_plugin_create(
    const char* settingsJson, char* error, std::size_t errorSize) {
  try {
    auto settings = visnav::rosbridge::parseRosbridgeSettings(settingsJson ? settingsJson : "{}");
    return new visnav::rosbridge::RosbridgeProvider(std::move(settings));
  } catch (const std::exception& e) {
    visnav::rosbridge::writeError(error, errorSize, e.what());
  } catch (...) {
    visnav::rosbridge::writeError(error, errorSize, "unknown error");
  }
  return nullptr;
}

VISNAV_PLUGIN_EXPORT void visnav_plugin_destroy(visnav::hardware::DeviceProvider* provider) {
  delete provider;
}
