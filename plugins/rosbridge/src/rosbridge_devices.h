#pragma once
// The devices of a robot behind rosbridge: the base (nav_msgs/Odometry in, geometry_msgs/Twist
// out), the pan-tilt (sensor_msgs/JointState in; Float64MultiArray, JointState velocities or a
// TwistStamped for MoveIt Servo out) and the cameras (CompressedImage / Image in). Readings
// come from the RobotInbox, stamped with their acquisition time on the engine's clock
// (t - age). A lost connection, or a stream silent for longer than its limit, makes the read
// throw with a message naming the server and the topic: the engine's device guard then latches
// a safe stop and commands zero (docs/hardware.md, "rosbridge").

#include <memory>

#include "link.h"
#include "robot_inbox.h"
#include "visnav/hardware/devices.h"

namespace visnav::rosbridge {

/// Sends commands at most at `rateHz` while unchanged, at once when they change.
class CommandThrottle {
 public:
  explicit CommandThrottle(double rateHz) : period_(std::chrono::duration<double>(1.0 / rateHz)) {}
  bool due(const std::vector<double>& command, SteadyTime now);

 private:
  std::chrono::duration<double> period_;
  std::vector<double> last_;
  SteadyTime sentAt_{};
};

class RosBase final : public hardware::MobileBase {
 public:
  RosBase(std::shared_ptr<RobotInbox> inbox, std::shared_ptr<Link> link);
  std::string name() const override { return "base"; }
  void setTwist(const geometry::Twist2D& cmd, hardware::Time t) override;
  hardware::Odometry readOdometry(hardware::Time t) override;
  hardware::BaseLimits limits() const override { return settings_.limits; }

 private:
  std::shared_ptr<RobotInbox> inbox_;
  std::shared_ptr<Link> link_;
  BaseSettings settings_;
  CommandThrottle throttle_;
};

class RosPanTilt final : public hardware::PanTilt {
 public:
  RosPanTilt(std::shared_ptr<RobotInbox> inbox, std::shared_ptr<Link> link);
  std::string name() const override { return "pantilt"; }
  void setRates(double panRate, double tiltRate, hardware::Time t) override;
  hardware::PanTiltState read(hardware::Time t) override;
  hardware::PanTiltLimits limits() const override { return settings_.limits; }

 private:
  std::shared_ptr<RobotInbox> inbox_;
  std::shared_ptr<Link> link_;
  PanTiltSettings settings_;
  CommandThrottle throttle_;
};

class RosCamera final : public hardware::Camera {
 public:
  RosCamera(std::shared_ptr<RobotInbox> inbox, std::shared_ptr<Link> link, std::size_t index);
  std::string name() const override { return settings_.name; }
  hardware::CameraKind kind() const override { return settings_.kind; }
  geometry::CameraIntrinsics intrinsics() const override { return settings_.intrinsics; }
  geometry::ParabolicOmniModel omniModel() const override { return settings_.mirror.model; }
  hardware::Frame grab(hardware::Time t) override;

 private:
  std::shared_ptr<RobotInbox> inbox_;
  std::shared_ptr<Link> link_;
  std::size_t index_;
  CameraSettings settings_;
};

/// The publications the settings ask for: (topic, ROS type), advertised after every connect.
std::vector<std::pair<std::string, std::string>> publications(const RosbridgeSettings& s);

}  // namespace visnav::rosbridge
