#include "rosbridge_settings.h"

#include <cmath>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "visnav/vision/calibration_file.h"

namespace visnav::rosbridge {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& field, const std::string& what) {
  throw std::runtime_error("settings." + field + ": " + what);
}

/// An object whose keys are all in `known`; `path` names it in errors ("base").
const json& object(const json& parent, const char* key, const std::string& path,
                   std::initializer_list<const char*> known) {
  const auto& o = parent[key];
  if (!o.is_object()) fail(path, "expected an object");
  for (const auto& [k, v] : o.items()) {
    bool ok = false;
    for (const char* n : known) ok = ok || k == n;
    if (!ok) fail(path + "." + k, "unknown setting");
  }
  return o;
}

std::string prefix(const std::string& path) {
  return path.empty() ? "" : path + ".";
}

double positive(const json& o, const char* key, const std::string& path, double fallback) {
  if (!o.contains(key)) return fallback;
  if (!o[key].is_number() || !(o[key].get<double>() > 0.0) || !std::isfinite(o[key].get<double>()))
    fail(prefix(path) + key, "expected a number > 0");
  return o[key].get<double>();
}

double nonNegative(const json& o, const char* key, const std::string& path, double fallback) {
  if (!o.contains(key)) return fallback;
  if (!o[key].is_number() || !(o[key].get<double>() >= 0.0))
    fail(prefix(path) + key, "expected a number >= 0");
  return o[key].get<double>();
}

std::string str(const json& o, const char* key, const std::string& path, std::string fallback,
                bool topic = false) {
  if (!o.contains(key)) return fallback;
  if (!o[key].is_string() || o[key].get<std::string>().empty())
    fail(prefix(path) + key, "expected a non-empty string");
  auto s = o[key].get<std::string>();
  if (topic && s.front() != '/') fail(prefix(path) + key, "\"" + s + "\": a topic starts with /");
  return s;
}

/// The robot-side command timeout a profile must state (docs/hardware.md).
double robotTimeout(const json& o, const std::string& path, double cmdRateHz, const char* what) {
  const char* key = "robot_cmd_timeout_s";
  if (!o.contains(key))
    fail(prefix(path) + key,
         std::string("required: set ") + what +
             " on the robot so it stops by itself when VisNav dies, and state it here");
  const double t = positive(o, key, path, 0);
  if (t < 2.0 / cmdRateHz)
    fail(prefix(path) + key, std::to_string(t) + " s is shorter than two command periods at " +
                                 std::to_string(cmdRateHz) + " Hz (cmd_rate_hz)");
  return t;
}

BaseSettings parseBase(const json& s) {
  const auto& o =
      object(s, "base", "base",
             {"odometry_topic", "odom_frame", "base_frame", "cmd_vel_topic", "odometry_throttle_ms",
              "cmd_rate_hz", "silence_ms", "robot_cmd_timeout_s", "max_v", "max_omega"});
  BaseSettings b;
  b.odometryTopic = str(o, "odometry_topic", "base", b.odometryTopic, true);
  b.odomFrame = str(o, "odom_frame", "base", b.odomFrame);
  b.baseFrame = str(o, "base_frame", "base", b.baseFrame);
  b.cmdVelTopic = str(o, "cmd_vel_topic", "base", b.cmdVelTopic, true);
  b.odometryThrottleMs = nonNegative(o, "odometry_throttle_ms", "base", b.odometryThrottleMs);
  b.cmdRateHz = positive(o, "cmd_rate_hz", "base", b.cmdRateHz);
  b.silenceMs = positive(o, "silence_ms", "base", b.silenceMs);
  b.robotCmdTimeoutS = robotTimeout(o, "base", b.cmdRateHz, "the base driver's cmd_vel timeout");
  b.limits.maxV = positive(o, "max_v", "base", b.limits.maxV);
  b.limits.maxOmega = positive(o, "max_omega", "base", b.limits.maxOmega);
  return b;
}

PanTiltSettings parsePanTilt(const json& s) {
  const auto& o =
      object(s, "pantilt", "pantilt",
             {"joint_states_topic", "pan_joint", "tilt_joint", "command", "command_topic",
              "servo_frame", "cmd_rate_hz", "silence_ms", "robot_cmd_timeout_s"});
  PanTiltSettings p;
  p.jointStatesTopic = str(o, "joint_states_topic", "pantilt", p.jointStatesTopic, true);
  p.panJoint = str(o, "pan_joint", "pantilt", p.panJoint);
  p.tiltJoint = str(o, "tilt_joint", "pantilt", p.tiltJoint);
  const auto command = str(o, "command", "pantilt", "velocity_array");
  if (command == "velocity_array") {
    p.command = PanTiltCommand::VelocityArray;
  } else if (command == "joint_state") {
    p.command = PanTiltCommand::JointState;
  } else if (command == "servo_twist") {
    p.command = PanTiltCommand::ServoTwist;
    p.commandTopic = "/servo_node/delta_twist_cmds";
  } else {
    fail("pantilt.command",
         "\"" + command + "\" (expected velocity_array, joint_state or servo_twist)");
  }
  p.commandTopic = str(o, "command_topic", "pantilt", p.commandTopic, true);
  p.servoFrame = str(o, "servo_frame", "pantilt", p.servoFrame);
  p.cmdRateHz = positive(o, "cmd_rate_hz", "pantilt", p.cmdRateHz);
  p.silenceMs = positive(o, "silence_ms", "pantilt", p.silenceMs);
  p.robotCmdTimeoutS = robotTimeout(o, "pantilt", p.cmdRateHz,
                                    p.command == PanTiltCommand::ServoTwist
                                        ? "MoveIt Servo's incoming_command_timeout"
                                        : "the pan-tilt controller's command timeout");
  return p;
}

CameraSettings parseCamera(const json& c, const std::string& path) {
  if (!c.is_object()) fail(path, "expected an object");
  for (const auto& [k, v] : c.items())
    if (k != "name" && k != "topic" && k != "type" && k != "frame_id" && k != "throttle_ms" &&
        k != "stale_ms" && k != "kind" && k != "calibration" && k != "mirror")
      fail(path + "." + k, "unknown setting");
  CameraSettings cam;
  cam.name = str(c, "name", path, cam.name);
  if (!c.contains("topic")) fail(path + ".topic", "required (e.g. /camera/image_raw/compressed)");
  cam.topic = str(c, "topic", path, "", true);
  const auto type = str(c, "type", path, "compressed");
  if (type != "compressed" && type != "raw")
    fail(path + ".type", "\"" + type + "\" (expected compressed or raw)");
  cam.compressed = type == "compressed";
  if (c.contains("frame_id")) cam.frameId = str(c, "frame_id", path, "");
  cam.throttleMs = nonNegative(c, "throttle_ms", path, cam.throttleMs);
  cam.staleMs = positive(c, "stale_ms", path, cam.staleMs);
  const auto kind = str(c, "kind", path, "perspective");
  if (kind == "omni")
    cam.kind = hardware::CameraKind::Omnidirectional;
  else if (kind != "perspective")
    fail(path + ".kind", "\"" + kind + "\" (expected perspective or omni)");
  if (c.contains("mirror")) {
    if (cam.kind != hardware::CameraKind::Omnidirectional)
      fail(path + ".mirror", "only for \"kind\": \"omni\"");
    try {
      cam.mirror = hardware::parseOmniMirror(c["mirror"], path + ".mirror", cam.mirror);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(std::string("settings.") + e.what());
    }
  }
  if (c.contains("calibration")) {
    const auto file = str(c, "calibration", path, "");
    try {
      cam.intrinsics = vision::loadCameraCalibration(file).intrinsics;
    } catch (const std::exception& e) {
      fail(path + ".calibration", e.what());
    }
  } else if (cam.kind == hardware::CameraKind::Perspective) {
    fail(path + ".calibration",
         "a perspective camera needs its calibration file (OpenCV YAML/XML or ROS camera_info)");
  }
  return cam;
}

}  // namespace

std::string rosType(const std::string& package, const std::string& name, RosVersion version) {
  return version == RosVersion::Ros2 ? package + "/msg/" + name : package + "/" + name;
}

RosbridgeSettings parseRosbridgeSettings(const std::string& text) {
  json s;
  try {
    s = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range (1e99999)
    throw std::runtime_error(std::string("settings: not JSON: ") + e.what());
  }
  if (!s.is_object()) throw std::runtime_error("settings: expected a JSON object");
  static const char* known[] = {"url",
                                "ros_version",
                                "stamps",
                                "max_latency_ms",
                                "connect_timeout_ms",
                                "reconnect_min_ms",
                                "reconnect_max_ms",
                                "base",
                                "pantilt",
                                "cameras"};
  for (const auto& [key, value] : s.items()) {
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (!ok) fail(key, "unknown setting");
  }
  RosbridgeSettings r;
  r.url = str(s, "url", "", "");
  if (r.url.rfind("ws://", 0) != 0 && r.url.rfind("wss://", 0) != 0)
    fail("url", r.url.empty() ? "required: the rosbridge server, e.g. ws://robot:9090"
                              : "\"" + r.url + "\": expected ws://host:port or wss://host:port");
  if (s.contains("ros_version")) {
    if (!s["ros_version"].is_number_integer() ||
        (s["ros_version"].get<int>() != 1 && s["ros_version"].get<int>() != 2))
      fail("ros_version", "expected 1 or 2");
    r.rosVersion = s["ros_version"].get<int>() == 1 ? RosVersion::Ros1 : RosVersion::Ros2;
  }
  const auto stamps = str(s, "stamps", "", "header");
  if (stamps == "arrival")
    r.stamps = StampSource::Arrival;
  else if (stamps != "header")
    fail("stamps", "\"" + stamps + "\" (expected header or arrival)");
  r.maxLatencyMs = positive(s, "max_latency_ms", "", r.maxLatencyMs);
  r.connectTimeoutMs = positive(s, "connect_timeout_ms", "", r.connectTimeoutMs);
  r.reconnectMinMs = positive(s, "reconnect_min_ms", "", r.reconnectMinMs);
  r.reconnectMaxMs = positive(s, "reconnect_max_ms", "", r.reconnectMaxMs);
  if (r.reconnectMaxMs < r.reconnectMinMs)
    fail("reconnect_max_ms", "must not be below reconnect_min_ms");
  if (s.contains("base")) r.base = parseBase(s);
  if (s.contains("pantilt")) r.panTilt = parsePanTilt(s);
  if (s.contains("cameras")) {
    if (!s["cameras"].is_array()) fail("cameras", "expected an array");
    for (std::size_t i = 0; i < s["cameras"].size(); ++i) {
      r.cameras.push_back(parseCamera(s["cameras"][i], "cameras[" + std::to_string(i) + "]"));
      for (std::size_t j = 0; j < i; ++j)
        if (r.cameras[j].name == r.cameras[i].name)
          fail("cameras[" + std::to_string(i) + "].name", "\"" + r.cameras[i].name +
                                                              "\" is already used by cameras[" +
                                                              std::to_string(j) + "]");
    }
  }
  if (!r.base && !r.panTilt && r.cameras.empty())
    throw std::runtime_error("settings: nothing to connect: give base, pantilt and/or cameras");
  return r;
}

}  // namespace visnav::rosbridge
