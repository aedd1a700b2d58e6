// The rosbridge protocol in plain code: the operations' JSON, ROS messages <-> samples (REP-103
// to the thesis's axes), images decoded, the inbox's frame checks and acquisition times, the
// settings' checks. Every bad input is refused naming the topic / setting and the field.
#include "test_rosbridge_protocol.h"
#include "visnav_build_paths.h"

#include <QtTest>
#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "base64.h"
#include "robot_inbox.h"
#include "ros_messages.h"
#include "rosbridge_settings.h"
#include "visnav/hardware/hardware_profile.h"

using namespace visnav;
using namespace visnav::rosbridge;
using nlohmann::json;

namespace {

const std::string kWs = "ws://";

QString errorOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

std::string jpegBase64(int w, int h, cv::Scalar colour) {
  cv::Mat img(h, w, CV_8UC3, colour);
  std::vector<std::uint8_t> buf;
  cv::imencode(".jpg", img, buf);
  return base64Encode(buf.data(), buf.size());
}

std::string settingsJson(const std::string& extra = "") {
  return R"({"url": ")" + kWs + "robot:9090" + R"(", "stamps": "header", "max_latency_ms": 500,
    "base": {"robot_cmd_timeout_s": 0.5}, "cameras": [{"topic": "/cam/compressed", "kind": "omni",
    "mirror": {"size": 64}, "frame_id": "camera"}])" +
         extra + "}";
}

std::string publish(const std::string& topic, const json& msg) {
  return publishOp(topic, msg);
}

double wallNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

void TestRosbridgeProtocol::operationsAreRosbridgeV2Json() {
  const auto sub = json::parse(subscribeOp("/odom", "nav_msgs/msg/Odometry", 20));
  QCOMPARE(sub["op"].get<std::string>(), std::string("subscribe"));
  QCOMPARE(sub["topic"].get<std::string>(), std::string("/odom"));
  QCOMPARE(sub["type"].get<std::string>(), std::string("nav_msgs/msg/Odometry"));
  QCOMPARE(sub["throttle_rate"].get<int>(), 20);
  QCOMPARE(sub["queue_length"].get<int>(), 1);
  QCOMPARE(json::parse(unsubscribeOp("/odom"))["op"].get<std::string>(),
           std::string("unsubscribe"));
  const auto adv = json::parse(advertiseOp("/cmd_vel", "geometry_msgs/Twist"));
  QCOMPARE(adv["op"].get<std::string>(), std::string("advertise"));
  QCOMPARE(adv["type"].get<std::string>(), std::string("geometry_msgs/Twist"));
  const auto pub = json::parse(publishOp("/cmd_vel", twistMsg({0.3, -0.2})));
  QCOMPARE(pub["msg"]["linear"]["x"].get<double>(), 0.3);
  QCOMPARE(pub["msg"]["angular"]["z"].get<double>(), -0.2);
  QCOMPARE(pub["msg"]["linear"]["y"].get<double>(), 0.0);
  QCOMPARE(rosType("nav_msgs", "Odometry", RosVersion::Ros1), std::string("nav_msgs/Odometry"));
}

void TestRosbridgeProtocol::twistStampedForMoveItServo() {
  const auto ros2 = angularTwistStampedMsg(0, -0.1, 0.4, 12.25, "camera_link", RosVersion::Ros2);
  QCOMPARE(ros2["header"]["frame_id"].get<std::string>(), std::string("camera_link"));
  QCOMPARE(ros2["header"]["stamp"]["sec"].get<int>(), 12);
  QCOMPARE(ros2["header"]["stamp"]["nanosec"].get<int>(), 250000000);
  QCOMPARE(ros2["twist"]["angular"]["z"].get<double>(), 0.4);
  const auto ros1 = angularTwistStampedMsg(0, 0, 0, 3.5, "tool0", RosVersion::Ros1);
  QCOMPARE(ros1["header"]["stamp"]["nsecs"].get<int>(), 500000000);
  QVERIFY(ros1["header"].contains("seq"));
}

void TestRosbridgeProtocol::odometryToThesisAxes() {
  // REP-103: x forward, y left; thesis R: z forward, x left (docs/frames.md).
  OdometrySample o;
  o.header = {1700000000.5, "odom"};
  o.childFrameId = "base_link";
  o.pose = {0.7, 2.0, 1.2};  // x_R (left), z_R (forward), theta
  o.twist = {0.4, -0.3};
  for (auto v : {RosVersion::Ros1, RosVersion::Ros2}) {
    const auto msg = odometryMsg(o, v);
    QCOMPARE(msg["pose"]["pose"]["position"]["x"].get<double>(), 2.0);  // forward
    QCOMPARE(msg["pose"]["pose"]["position"]["y"].get<double>(), 0.7);  // left
    const auto back = parseOdometry(msg, "/odom");
    QVERIFY(std::abs(back.pose.theta - 1.2) < 1e-12);
    QCOMPARE(back.pose.x, 0.7);
    QCOMPARE(back.pose.z, 2.0);
    QCOMPARE(back.twist.v, 0.4);
    QCOMPARE(back.twist.omega, -0.3);
    QVERIFY(std::abs(back.header.stamp - 1700000000.5) < 1e-6);
    QCOMPARE(back.childFrameId, std::string("base_link"));
  }
  // A yaw of 90 degrees (quaternion z = w = sqrt(1/2)) is theta = pi/2.
  auto msg = odometryMsg(o, RosVersion::Ros2);
  msg["pose"]["pose"]["orientation"] = {
      {"x", 0}, {"y", 0}, {"z", std::sqrt(0.5)}, {"w", std::sqrt(0.5)}};
  QVERIFY(std::abs(parseOdometry(msg, "/odom").pose.theta - M_PI / 2) < 1e-12);
}

void TestRosbridgeProtocol::badOdometryNamesTopicAndField() {
  OdometrySample o;
  o.header = {10, "odom"};
  auto msg = odometryMsg(o, RosVersion::Ros2);
  msg["pose"]["pose"]["orientation"].erase("w");
  QCOMPARE(errorOf([&] { parseOdometry(msg, "/odom"); }),
           QString("/odom: msg.pose.pose.orientation.w: missing"));
  msg = odometryMsg(o, RosVersion::Ros2);
  msg["pose"]["pose"]["orientation"]["w"] = 3.0;
  QVERIFY(errorOf([&] { parseOdometry(msg, "/odom"); }).contains("not a unit quaternion"));
  msg = odometryMsg(o, RosVersion::Ros2);
  msg["twist"]["twist"]["linear"]["x"] = "fast";
  QCOMPARE(errorOf([&] { parseOdometry(msg, "/odom"); }),
           QString("/odom: msg.twist.twist.linear.x: expected a number"));
  msg = odometryMsg(o, RosVersion::Ros2);
  msg["header"]["stamp"]["nanosec"] = 2e9;
  QVERIFY(errorOf([&] {
            parseOdometry(msg, "/odom");
          }).startsWith("/odom: msg.header.stamp: out of range"));
  // Negative control: the unmodified message parses.
  QVERIFY(errorOf([&] { parseOdometry(odometryMsg(o, RosVersion::Ros2), "/odom"); }).isEmpty());
}

void TestRosbridgeProtocol::envelopeErrors() {
  json doc;
  QVERIFY(errorOf([&] {
            parseIncoming("{\"op\": \"publish\", ", doc);
          }).startsWith("message: not JSON"));
  QCOMPARE(errorOf([&] { parseIncoming("[1, 2]", doc); }),
           QString("message: expected a JSON object"));
  QCOMPARE(errorOf([&] { parseIncoming("{\"topic\": \"/x\"}", doc); }),
           QString("message: op: expected a string"));
  QCOMPARE(errorOf([&] { parseIncoming(R"({"op": "publish", "topic": "/odom", "msg": 3})", doc); }),
           QString("/odom: msg: expected an object"));
  // A number beyond double's range is nlohmann's out_of_range, not a parse_error: it must be
  // the same clear refusal (it aborted the plugin before; found by fuzz_drive_script in CI).
  QVERIFY(errorOf([&] {
            parseIncoming(R"({"op": "publish", "topic": "/odom", "msg": {"x": 1e99999}})", doc);
          }).startsWith("message: not JSON"));
  QVERIFY(errorOf([] {
            parseRosbridgeSettings(R"({"url": 1e99999})");
          }).startsWith("settings: not JSON"));
  const auto other = parseIncoming(R"({"op": "call_service", "service": "/x"})", doc);
  QVERIFY(other.kind == Incoming::Kind::Other);
  QCOMPARE(other.op, std::string("call_service"));
}

void TestRosbridgeProtocol::compressedImageDecodes() {
  const auto msg = compressedImageMsg(jpegBase64(64, 48, {200, 100, 50}), "jpeg", 5.0, "camera",
                                      RosVersion::Ros1);
  const auto img = parseCompressedImage(msg, "/cam/compressed");
  QCOMPARE(img.bgr.cols, 64);
  QCOMPARE(img.bgr.rows, 48);
  QCOMPARE(img.bgr.type(), CV_8UC3);
  const auto mean = cv::mean(img.bgr);
  QVERIFY(std::abs(mean[0] - 200) < 4 && std::abs(mean[1] - 100) < 4 && std::abs(mean[2] - 50) < 4);
  auto bad = msg;
  const std::uint8_t junk[] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  bad["data"] = base64Encode(junk, sizeof junk);
  QCOMPARE(errorOf([&] { parseCompressedImage(bad, "/cam/compressed"); }),
           QString("/cam/compressed: msg.data: undecodable image (9 bytes, format \"jpeg\")"));
  bad["data"] = "not base64!";
  QCOMPARE(errorOf([&] { parseCompressedImage(bad, "/cam/compressed"); }),
           QString("/cam/compressed: msg.data: not base64"));
}

void TestRosbridgeProtocol::rawImageRgbToBgr() {
  // 2x1 rgb8: red, green; step 6.
  const std::uint8_t px[] = {255, 0, 0, 0, 255, 0};
  json msg{{"header", headerMsg(1, "camera", RosVersion::Ros2)},
           {"width", 2},
           {"height", 1},
           {"encoding", "rgb8"},
           {"is_bigendian", 0},
           {"step", 6},
           {"data", base64Encode(px, 6)}};
  const auto img = parseRawImage(msg, "/cam/raw");
  QCOMPARE(img.bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255));
  QCOMPARE(img.bgr.at<cv::Vec3b>(0, 1), cv::Vec3b(0, 255, 0));
  msg["step"] = 7;
  QCOMPARE(errorOf([&] { parseRawImage(msg, "/cam/raw"); }),
           QString("/cam/raw: msg.data: 6 bytes for 1 rows of 7"));
  msg["encoding"] = "16UC1";
  QVERIFY(errorOf([&] {
            parseRawImage(msg, "/cam/raw");
          }).startsWith("/cam/raw: msg.encoding: \"16UC1\""));
}

void TestRosbridgeProtocol::jointStatePicksNamedJoints() {
  const auto msg =
      jointStateMsg({"wheel", "tilt_joint", "pan_joint"}, {9, -0.2, 0.5}, 1, RosVersion::Ros2);
  const auto s = parseJointState(msg, "/joint_states", "pan_joint", "tilt_joint");
  QCOMPARE(*s.pan, 0.5);
  QCOMPARE(*s.tilt, -0.2);
  auto bad = msg;
  bad["position"] = {1.0};
  QCOMPARE(errorOf([&] { parseJointState(bad, "/joint_states", "pan_joint", "tilt_joint"); }),
           QString("/joint_states: msg.position: 1 positions for 3 joint names"));
}

void TestRosbridgeProtocol::base64RoundTrip() {
  std::vector<std::uint8_t> data;
  for (int n = 0; n < 40; ++n) {
    const auto text = base64Encode(data.data(), data.size());
    QCOMPARE(*base64Decode(text), data);
    data.push_back(static_cast<std::uint8_t>(n * 37 + 11));
  }
  QCOMPARE(base64Encode(reinterpret_cast<const std::uint8_t*>("Man"), 3), std::string("TWFu"));
  QVERIFY(!base64Decode("TWF"));   // length
  QVERIFY(!base64Decode("T=Fu"));  // padding in the middle
  QVERIFY(!base64Decode("TW*u"));  // character
}

void TestRosbridgeProtocol::inboxStampsFromHeaders() {
  RobotInbox inbox(parseRosbridgeSettings(settingsJson()));
  const auto wall = std::chrono::system_clock::now();
  const auto steady = std::chrono::steady_clock::now();
  const double now = std::chrono::duration<double>(wall.time_since_epoch()).count();
  OdometrySample o;
  o.header = {now - 0.080, "odom"};  // 80 ms latency
  o.childFrameId = "base_link";
  o.pose = {0, 1.5, 0};
  QCOMPARE(inbox.receive(publish("/odom", odometryMsg(o, RosVersion::Ros2)), wall, steady),
           std::string());
  const auto got = inbox.odometry();
  QVERIFY(got);
  const double latencyMs =
      std::chrono::duration<double, std::milli>(steady - got->acquired).count();
  QVERIFY2(std::abs(latencyMs - 80) < 0.5, qPrintable(QString::number(latencyMs)));
  QCOMPARE(got->sample.pose.z, 1.5);
  // Stamps 3 s old: the clocks are not synchronised; said so, and stamped on arrival.
  o.header.stamp = now - 3;
  const auto p = inbox.receive(publish("/odom", odometryMsg(o, RosVersion::Ros2)), wall, steady);
  QVERIFY2(QString::fromStdString(p).startsWith(
               "/odom: msg.header.stamp: 3000 ms behind the local clock"),
           p.c_str());
  QVERIFY(inbox.odometry()->acquired == steady);
}

void TestRosbridgeProtocol::inboxRefusesWrongFramesAndImages() {
  RobotInbox inbox(parseRosbridgeSettings(settingsJson()));
  const auto wall = std::chrono::system_clock::now();
  const auto steady = std::chrono::steady_clock::now();
  OdometrySample o;
  o.header = {wallNow(), "map"};
  o.childFrameId = "base_link";
  QCOMPARE(
      inbox.receive(publish("/odom", odometryMsg(o, RosVersion::Ros2)), wall, steady),
      std::string(
          "/odom: msg.header.frame_id: \"map\", expected \"odom\" (settings.base.odom_frame)"));
  QVERIFY(!inbox.odometry());
  QCOMPARE(inbox.problem("/odom").substr(0, 25), std::string("/odom: msg.header.frame_i"));
  // ROS 1's leading slash is the same frame.
  o.header.frameId = "/odom";
  QCOMPARE(inbox.receive(publish("/odom", odometryMsg(o, RosVersion::Ros1)), wall, steady),
           std::string());
  QVERIFY(inbox.odometry());
  // Images: wrong size, wrong frame, undecodable; then a good one.
  auto img = compressedImageMsg(jpegBase64(32, 32, {1, 2, 3}), "jpeg", wallNow(), "camera",
                                RosVersion::Ros2);
  QCOMPARE(inbox.receive(publish("/cam/compressed", img), wall, steady),
           std::string("/cam/compressed: image 32x32, but camera pantilt expects 64x64"));
  img = compressedImageMsg(jpegBase64(64, 64, {1, 2, 3}), "jpeg", wallNow(), "optical",
                           RosVersion::Ros2);
  QVERIFY(QString::fromStdString(inbox.receive(publish("/cam/compressed", img), wall, steady))
              .contains("msg.header.frame_id: \"optical\", expected \"camera\""));
  img["data"] = "AAAA";
  img["header"]["frame_id"] = "camera";
  QVERIFY(QString::fromStdString(inbox.receive(publish("/cam/compressed", img), wall, steady))
              .contains("/cam/compressed: msg.data: undecodable image (3 bytes"));
  QVERIFY(!inbox.image(0));
  img = compressedImageMsg(jpegBase64(64, 64, {1, 2, 3}), "jpeg", wallNow(), "camera",
                           RosVersion::Ros2);
  QCOMPARE(inbox.receive(publish("/cam/compressed", img), wall, steady), std::string());
  QCOMPARE(inbox.image(0)->sample.cols, 64);
  // Unknown op, unknown topic, server status.
  QCOMPARE(inbox.receive(R"({"op": "png", "data": "x"})", wall, steady),
           std::string("message: unknown op \"png\" (VisNav handles publish and status)"));
  QCOMPARE(inbox.receive(publish("/other", json::object()), wall, steady),
           std::string("/other: a message on a topic VisNav did not subscribe to"));
  QCOMPARE(inbox.receive(R"({"op": "status", "level": "error", "msg": "Unknown topic /odom"})",
                         wall, steady),
           std::string("server status error: Unknown topic /odom"));
}

void TestRosbridgeProtocol::inboxCropsOmniFramesAroundTheMirrorCentre() {
  // The robot publishes its omni camera's full 160 x 120 frame; mirror.centre (100, 50) (what
  // `visnav-cli calibrate mirror` measures) crops the mirror.size 64 square around it, so the
  // marked centre pixel lands on the model's centre (31.5, 31.5 -> pixel 31 or 32).
  const auto settings = parseRosbridgeSettings(
      R"({"url": ")" + kWs + R"(robot:9090", "cameras": [{"topic": "/cam/raw", "type": "raw",
      "kind": "omni", "mirror": {"size": 64, "h": 20, "centre": [100, 50]}}]})");
  QVERIFY(settings.cameras[0].mirror.centre);
  RobotInbox inbox(settings);
  const auto wall = std::chrono::system_clock::now();
  const auto steady = std::chrono::steady_clock::now();
  auto rawMsg = [](const cv::Mat& rgb) {
    return json{{"header", headerMsg(wallNow(), "camera", RosVersion::Ros2)},
                {"width", rgb.cols},
                {"height", rgb.rows},
                {"encoding", "rgb8"},
                {"is_bigendian", 0},
                {"step", rgb.cols * 3},
                {"data", base64Encode(rgb.data, rgb.total() * 3)}};
  };
  cv::Mat frame(120, 160, CV_8UC3, cv::Scalar(10, 10, 10));
  frame.at<cv::Vec3b>(50, 100) = cv::Vec3b(255, 255, 255);  // rgb8: the marked centre
  QCOMPARE(inbox.receive(publish("/cam/raw", rawMsg(frame)), wall, steady), std::string());
  const cv::Mat got = inbox.image(0)->sample;
  QCOMPARE(got.cols, 64);
  QCOMPARE(got.rows, 64);
  cv::Point at;
  for (int y = 0; y < got.rows; ++y)
    for (int x = 0; x < got.cols; ++x)
      if (got.at<cv::Vec3b>(y, x)[0] > 128) at = {x, y};
  QVERIFY2(std::abs(at.x - 31.5) < 1 && std::abs(at.y - 31.5) < 1,
           qPrintable(QString("marker at %1, %2").arg(at.x).arg(at.y)));
  // A frame that does not hold the centre is refused, naming the setting.
  const cv::Mat small(40, 60, CV_8UC3, cv::Scalar(10, 10, 10));
  const auto problem = inbox.receive(publish("/cam/raw", rawMsg(small)), wall, steady);
  QVERIFY2(
      QString::fromStdString(problem).contains("image 60x40 does not hold the mirror centre") &&
          QString::fromStdString(problem).contains("settings.cameras[0].mirror.centre"),
      problem.c_str());
  // Settings: the centre is two non-negative pixel coordinates.
  QCOMPARE(errorOf([] {
             parseRosbridgeSettings(R"({"url": ")" + kWs + R"(r:9090", "cameras": [{"topic":
               "/cam", "kind": "omni", "mirror": {"centre": [-3, 4]}}]})");
           }),
           QString("settings.cameras[0].mirror.centre: expected [x, y], pixels in the camera's "
                   "image"));
}

void TestRosbridgeProtocol::settingsRefusedNamingTheField() {
  QVERIFY(errorOf([] { parseRosbridgeSettings(settingsJson()); }).isEmpty());  // control
  QCOMPARE(
      errorOf(
          [] { parseRosbridgeSettings(R"({"url": ")" + kWs + "r:9090" + R"(", "base": {}})"); }),
      QString("settings.base.robot_cmd_timeout_s: required: set the base driver's cmd_vel "
              "timeout on the robot so it stops by itself when VisNav dies, and state it here"));
  QVERIFY(
      errorOf([] {
        parseRosbridgeSettings(R"({"url": ")" + kWs + "r:9090" +
                               R"(", "base": {"robot_cmd_timeout_s": 0.05}})");
      })
          .startsWith(
              "settings.base.robot_cmd_timeout_s: 0.050000 s is shorter than two command periods"));
  QCOMPARE(errorOf([] {
             parseRosbridgeSettings(R"({"url": ")" + kWs + "r:9090" +
                                    R"(", "base": {"robot_cmd_timeout_s": 1, "silence": 5}})");
           }),
           QString("settings.base.silence: unknown setting"));
  QCOMPARE(errorOf([] {
             parseRosbridgeSettings(R"({"url": ")" + std::string("http:") + "/" + "/r" +
                                    R"(", "base": {}})");
           }),
           QString("settings.url: \"http://r\": expected ws://host:port or wss://host:port"));
  QCOMPARE(errorOf([] {
             parseRosbridgeSettings(
                 R"({"url": ")" + kWs + "r:9090" +
                 R"(", "pantilt": {"command": "position", "robot_cmd_timeout_s": 1}})");
           }),
           QString("settings.pantilt.command: \"position\" (expected velocity_array, joint_state "
                   "or servo_twist)"));
  QCOMPARE(errorOf([] {
             parseRosbridgeSettings(R"({"url": ")" + kWs + "r:9090" +
                                    R"(", "cameras": [{"topic": "cam"}]})");
           }),
           QString("settings.cameras[0].topic: \"cam\": a topic starts with /"));
  QCOMPARE(
      errorOf([] {
        parseRosbridgeSettings(R"({"url": ")" + kWs + "r:9090" +
                               R"(", "cameras": [{"topic": "/cam"}]})");
      }),
      QString("settings.cameras[0].calibration: a perspective camera needs its calibration file "
              "(OpenCV YAML/XML or ROS camera_info)"));
  const auto servo = parseRosbridgeSettings(
      R"({"url": ")" + kWs + "r:9090" +
      R"(", "pantilt": {"command": "servo_twist", "robot_cmd_timeout_s": 0.2}})");
  QCOMPARE(servo.panTilt->commandTopic, std::string("/servo_node/delta_twist_cmds"));
}

void TestRosbridgeProtocol::shippedProfileIsValid() {
  // resources/profiles/rosbridge-robot.json: every setting valid; only the calibration file,
  // which each robot brings, is missing, and that is named.
  const auto profile = visnav::hardware::loadHardwareProfile(
      std::filesystem::path(visnav::build_paths::sourceDir()) /
      "resources/profiles/rosbridge-robot.json");
  QCOMPARE(profile.devices.at(0).plugin, std::string("rosbridge"));
  const auto error = errorOf([&] { parseRosbridgeSettings(profile.devices[0].settingsJson); });
  QVERIFY2(error.startsWith("settings.cameras[0].calibration: ") && error.contains("camera.yaml"),
           qPrintable(error));
  auto settings = json::parse(profile.devices[0].settingsJson);
  settings["cameras"][0].erase("calibration");
  settings["cameras"][0]["kind"] = "omni";
  const auto s = parseRosbridgeSettings(settings.dump());
  QCOMPARE(s.base->silenceMs, 50.0);
  QCOMPARE(s.base->robotCmdTimeoutS, 0.5);
  QCOMPARE(s.panTilt->robotCmdTimeoutS, 0.5);
}

QTEST_GUILESS_MAIN(TestRosbridgeProtocol)
