#pragma once
// A fake robot behind a rosbridge server, in process (QWebSocketServer on a thread of its own),
// speaking the real rosbridge v2 protocol: it takes advertise / subscribe / unsubscribe /
// publish, integrates the geometry_msgs/Twist commands it receives into its odometry (eq. 2.25,
// with the base driver's cmd_vel timeout), publishes nav_msgs/Odometry, sensor_msgs/
// CompressedImage (JPEG) and JointState to its subscribers with header stamps, and can be made
// to fail: drop the connections (and refuse new ones), stay connected but go silent, or send
// raw text. For the tests (tests/rosbridge) and `visnav-cli bench hardware`.

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ros_messages.h"

namespace visnav::rosbridge {

struct FakeRobotOptions {
  std::string odometryTopic = "/odom", cmdVelTopic = "/cmd_vel";
  std::string imageTopic = "/camera/image_raw/compressed";
  std::string jointStatesTopic = "/joint_states";
  std::string panTiltCommandTopic = "/pan_tilt_velocity_controller/commands";
  std::string panJoint = "pan_joint", tiltJoint = "tilt_joint";
  std::string odomFrame = "odom", baseFrame = "base_link", cameraFrame = "camera";
  RosVersion version = RosVersion::Ros2;
  double odometryHz = 100, imageHz = 15, jointStatesHz = 50;
  double latencyMs = 0;      ///< header stamps are this much older than the send time
  double cmdTimeoutS = 0.5;  ///< the base driver's cmd_vel timeout
  int imageWidth = 320, imageHeight = 240;
};

class FakeRosbridgeRobot {
 public:
  using SteadyTime = std::chrono::steady_clock::time_point;
  explicit FakeRosbridgeRobot(FakeRobotOptions options = {});
  ~FakeRosbridgeRobot();
  FakeRosbridgeRobot(const FakeRosbridgeRobot&) = delete;
  FakeRosbridgeRobot& operator=(const FakeRosbridgeRobot&) = delete;

  std::string url() const;  ///< ws://127.0.0.1:<port>

  // Faults; each has taken effect on the server thread when the call returns.
  /// Close every connection; with refuseNew, connections made later are closed at once.
  void dropConnections(bool refuseNew);
  void acceptConnections();
  /// Keep the connections open but send nothing (or send again).
  void setSilent(bool silent);
  /// Send `text` as it is to every client.
  void sendRaw(const std::string& text);

  // Observations (thread-safe).
  geometry::RobotPose pose() const;
  geometry::Twist2D commanded() const;  ///< the twist in force (zero after the cmd timeout)
  double pan() const;
  /// Time of the first zero twist received at or after t.
  std::optional<SteadyTime> zeroCommandSince(SteadyTime t) const;
  /// Time of the first non-zero twist received at or after t.
  std::optional<SteadyTime> motionCommandSince(SteadyTime t) const;
  /// Time of the last message the robot sent on `topic` (epoch if none).
  SteadyTime lastSent(const std::string& topic) const;
  int connections() const;  ///< accepted so far
  int openConnections() const;
  std::vector<std::string> subscribed() const;  ///< topics with a subscriber now
  std::vector<std::string> advertised() const;  ///< "topic type"
  std::vector<std::string> problems() const;    ///< what the robot found wrong in its input
  std::size_t commandsReceived() const;

 private:
  struct Server;
  std::unique_ptr<Server> server_;
};

}  // namespace visnav::rosbridge
