#pragma once
// Settings of one rosbridge instance (docs/hardware.md, "rosbridge"): the server, and which
// topics, frames and rates the base, the pan-tilt (or an arm under MoveIt Servo) and the cameras
// use. Parsed and checked before anything connects; every error names the setting
// ("settings.base.silence_ms: expected a number > 0").

#include <optional>
#include <string>
#include <vector>

#include "ros_messages.h"
#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/hardware/devices.h"
#include "visnav/hardware/omni_mirror.h"

namespace visnav::rosbridge {

/// How sample times are found: from the message headers (robot and PC clocks synchronised,
/// e.g. by chrony, as ROS needs anyway) or the arrival time (no synchronisation; latency is
/// then not corrected).
enum class StampSource { Header, Arrival };

struct BaseSettings {
  std::string odometryTopic = "/odom", odomFrame = "odom", baseFrame = "base_link";
  std::string cmdVelTopic = "/cmd_vel";
  double odometryThrottleMs = 0;  ///< rosbridge throttle_rate (0 = every message)
  double cmdRateHz = 20;          ///< an unchanged command is re-sent at this rate
  double silenceMs = 100;         ///< no odometry for this long is a device fault
  /// The base driver's own cmd_vel timeout, set on the robot (it stops by itself when VisNav
  /// dies); required, and must exceed two command periods.
  double robotCmdTimeoutS = 0;
  hardware::BaseLimits limits;
};

enum class PanTiltCommand { VelocityArray, JointState, ServoTwist };

struct PanTiltSettings {
  std::string jointStatesTopic = "/joint_states";
  std::string panJoint = "pan_joint", tiltJoint = "tilt_joint";
  PanTiltCommand command = PanTiltCommand::VelocityArray;
  std::string commandTopic = "/pan_tilt_velocity_controller/commands";
  std::string servoFrame = "camera_link";  ///< ServoTwist: TwistStamped header.frame_id
  double cmdRateHz = 20, silenceMs = 200;
  /// The robot side's command timeout (the controller's, or MoveIt Servo's
  /// incoming_command_timeout); required, must exceed two command periods.
  double robotCmdTimeoutS = 0;
  hardware::PanTiltLimits limits;
};

struct CameraSettings {
  std::string name = "pantilt";
  std::string topic;
  bool compressed = true;  ///< sensor_msgs/CompressedImage, else sensor_msgs/Image
  std::string frameId;     ///< expected header.frame_id; empty = not checked
  double throttleMs = 0, staleMs = 500;
  hardware::CameraKind kind = hardware::CameraKind::Perspective;
  geometry::CameraIntrinsics intrinsics;  ///< from settings.calibration (perspective)
  /// settings.mirror (omni); with mirror.centre each image is cropped to the mirror.size square
  /// centred on it, so the robot may publish its camera's full frame.
  hardware::OmniMirror mirror;
};

struct RosbridgeSettings {
  std::string url;  ///< ws://host:9090
  RosVersion rosVersion = RosVersion::Ros2;
  StampSource stamps = StampSource::Header;
  double maxLatencyMs = 500;  ///< header stamps older than this: clocks not synchronised
  double connectTimeoutMs = 5000;
  double reconnectMinMs = 100, reconnectMaxMs = 2000;
  std::optional<BaseSettings> base;
  std::optional<PanTiltSettings> panTilt;
  std::vector<CameraSettings> cameras;
};

/// Throws std::runtime_error naming the setting. Calibration files are loaded here.
RosbridgeSettings parseRosbridgeSettings(const std::string& json);

/// The ROS type names for the configured ROS version ("nav_msgs/msg/Odometry" on ROS 2).
std::string rosType(const std::string& package, const std::string& name, RosVersion version);

}  // namespace visnav::rosbridge
