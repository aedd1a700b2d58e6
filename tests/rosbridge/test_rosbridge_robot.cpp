// The rosbridge plugin against an in-process fake rosbridge robot (QWebSocketServer, the real
// protocol): the engine drives it, its odometry integrates the twists, its compressed images
// arrive with the latency of their header stamps; a dropped or silent connection stops the
// robot within 100 ms (p99, wall clock), the link reconnects and the engine resumes only on
// Resume; malformed input and bad settings give clear messages and no crash.
#include "test_rosbridge_robot.h"
#include <QTemporaryDir>
#include "visnav_build_paths.h"

#include <unistd.h>
#include <QtTest>
#include <algorithm>
#include <cstdio>
#include <fstream>

#include "rosbridge_rig.h"
#include "visnav/hardware/plugin_registry.h"

using namespace visnav;
using namespace visnav::rosbridge;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

const std::string kWs = "ws://";

const fs::path kPlugin =
    fs::path(visnav::build_paths::pluginDir()) / "libvisnav-plugin-rosbridge.so";

hardware::ProviderHandle openPlugin(const std::string& settings) {
  return hardware::PluginRegistry::createFromFile(kPlugin, settings);
}

QString errorOf(const std::string& settings) {
  try {
    openPlugin(settings);
  } catch (const hardware::PluginError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

fs::path writeCalibration(const fs::path& dir, int w, int h) {
  const auto file = dir / "camera.yaml";
  std::ofstream(file)
      << "image_width: " << w << "\nimage_height: " << h
      << "\ncamera_name: fake\ncamera_matrix:\n  rows: 3\n  cols: 3\n  data: [300, 0, " << w / 2.0
      << ", 0, 300, " << h / 2.0
      << ", 0, 0, 1]\ndistortion_model: plumb_bob\ndistortion_coefficients:\n"
         "  rows: 1\n  cols: 5\n  data: [0, 0, 0, 0, 0]\n";
  return file;
}

double p99(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::ceil(0.99 * v.size())) - 1];
}

/// Everything written to stderr while fn runs.
std::string captureStderr(const std::function<void()>& fn) {
  std::fflush(stderr);
  char name[] = "/tmp/visnav-rosbridge-stderr-XXXXXX";
  const int fd = mkstemp(name);
  const int saved = dup(2);
  dup2(fd, 2);
  fn();
  std::fflush(stderr);
  dup2(saved, 2);
  close(saved);
  std::ifstream in(name);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  close(fd);
  std::remove(name);
  return text;
}

}  // namespace

RigOptions TestRosbridgeRobot::options() {
  RigOptions o;
  o.calibration =
      writeCalibration(tmp_.path().toStdString(), o.robot.imageWidth, o.robot.imageHeight);
  return o;
}

void TestRosbridgeRobot::drivesTheRobotAndReceivesImages() {
  auto o = options();
  o.robot.latencyMs = 80;  // header stamps 80 ms before the send
  o.silenceMs = 250;       // no stop measured here: tolerate a loaded machine
  RosbridgeRig rig(openPlugin, o);
  // The plugin advertised its commands and subscribed to every stream.
  const auto adv = rig.robot().advertised();
  QVERIFY(std::find(adv.begin(), adv.end(), "/cmd_vel geometry_msgs/msg/Twist") != adv.end());
  const auto subs = rig.robot().subscribed();
  for (const char* topic : {"/odom", "/joint_states", "/camera/image_raw/compressed"})
    QVERIFY2(std::find(subs.begin(), subs.end(), topic) != subs.end(), topic);
  // Drive an arc for 1.5 s: the robot integrates the published twists.
  rig.drive({0.3, 0.4});
  std::this_thread::sleep_for(1500ms);
  rig.drive({});
  std::this_thread::sleep_for(600ms);  // the dead-man (250 ms) lapses, zero is sent
  const auto truth = rig.robot().pose();
  const auto t = rig.engine().telemetry();
  QVERIFY2(!t->safeStop, t->stopReason.c_str());
  QVERIFY(rig.robot().commanded().v == 0);
  // Moved about 0.3 m/s for 1.5 s along an arc; the engine's odometry is the robot's.
  const double travelled = std::hypot(truth.x, truth.z);
  QVERIFY2(travelled > 0.3 && travelled < 0.6, qPrintable(QString::number(travelled)));
  QVERIFY(std::abs(truth.theta) > 0.4);
  QVERIFY(std::abs(t->odometry.pose.x - truth.x) < 1e-6 &&
          std::abs(t->odometry.pose.z - truth.z) < 1e-6);
  QVERIFY(std::abs(t->odometry.pose.theta - truth.theta) < 1e-6);
  // The compressed images arrive decoded, stamped at their header time: 80 ms before arrival.
  QCOMPARE(t->frames.size(), std::size_t(1));
  const auto& f = t->frames[0].frame;
  QCOMPARE(f.image.cols, 320);
  QCOMPARE(f.image.type(), CV_8UC3);
  const double ageMs = hardware::toSeconds(t->time - f.stamp) * 1000;
  QVERIFY2(ageMs >= 80 && ageMs < 80 + 67 + 100, qPrintable(QString::number(ageMs)));
  QVERIFY2(hardware::toSeconds(t->time - t->odometry.stamp) * 1000 >= 80, "odometry stamp latency");
}

void TestRosbridgeRobot::stopsOnDropAndSilenceResumesOnlyOnRequest() {
  RosbridgeRig rig(openPlugin, options());
  rig.drive({0.2, 0.0});
  std::vector<double> drop, silence;
  int spurious = 0;
  for (int i = 0; i < 8; ++i) {
    const auto fault = i % 2 ? LinkFault::Silence : LinkFault::Drop;
    const auto r = rig.inject(fault);
    (fault == LinkFault::Drop ? drop : silence).push_back(r.stopMs);
    QVERIFY2(r.heldUntilResume, "moved again without Resume");
    QVERIFY(r.resumed);
    spurious += r.spuriousStops;
    if (r.spuriousStops) qInfo("stop before injection %d: %s", i, r.spuriousReason.c_str());
    // A drop stops through "connection lost", or through the silence of the odometry when the
    // socket reports the close later than silence_ms (a loaded machine); silence never says lost.
    const auto reason = QString::fromStdString(r.reason);
    QVERIFY2(
        fault == LinkFault::Drop
            ? reason.contains("connection lost") || reason.contains("no odometry on /odom for")
            : reason.contains("no odometry on /odom for") && !reason.contains("connection lost"),
        r.reason.c_str());
  }
  std::vector<double> all = drop;
  all.insert(all.end(), silence.begin(), silence.end());
  const double silenceMin = *std::min_element(silence.begin(), silence.end());
  qInfo("stop ms: drop p99 %.1f, silence min %.1f p99 %.1f, all p99 %.1f", p99(drop), silenceMin,
        p99(silence), p99(all));
  QVERIFY2(p99(all) <= 100, qPrintable(QString::number(p99(all))));
  // Silence is found silence_ms (50) after the last odometry: the stop cannot come before it.
  QVERIFY2(silenceMin >= 50, qPrintable(QString::number(silenceMin)));
  QVERIFY(rig.robot().connections() >= 5);  // 1 + one reconnect per drop
}

void TestRosbridgeRobot::slowSilenceLimitMissesTheTarget() {
  // Negative control: with silence_ms 300 the same measurement exceeds 100 ms.
  auto o = options();
  o.silenceMs = 300;
  o.panTiltSilenceMs = 400;
  RosbridgeRig rig(openPlugin, o);
  rig.drive({0.2, 0.0});
  const auto r = rig.inject(LinkFault::Silence);
  QVERIFY2(r.stopMs > 300, qPrintable(QString::number(r.stopMs)));
}

void TestRosbridgeRobot::malformedInputIsReportedAndSurvived() {
  auto o = options();
  o.silenceMs = 250;  // reporting is tested here, not stop time: tolerate a loaded machine
  RosbridgeRig rig(openPlugin, o);
  rig.drive({0.2, 0.0});
  std::this_thread::sleep_for(200ms);
  const auto text = captureStderr([&] {
    rig.robot().sendRaw("{\"op\": \"publish\", \"topic\": ");
    rig.robot().sendRaw(R"({"op": "fragment", "id": "x", "data": "", "num": 0, "total": 2})");
    rig.robot().sendRaw(R"({"op": "publish", "topic": "/camera/image_raw/compressed", "msg":
      {"header": {"stamp": {"sec": 1, "nanosec": 0}, "frame_id": "camera"}, "format": "jpeg", "data": "AAAAAAAA"}})");
    rig.robot().sendRaw(R"({"op": "publish", "topic": "/odom", "msg": {"header": 5}})");
    std::this_thread::sleep_for(100ms);
  });
  QVERIFY2(text.find("message: not JSON") != std::string::npos, text.c_str());
  QVERIFY2(text.find("unknown op \"fragment\"") != std::string::npos, text.c_str());
  QVERIFY2(text.find("/camera/image_raw/compressed: msg.data: undecodable image (6 bytes") !=
               std::string::npos,
           text.c_str());
  QVERIFY2(text.find("/odom: msg.header: expected an object") != std::string::npos, text.c_str());
  QVERIFY(text.find("rosbridge ws://127.0.0.1:") != std::string::npos);
  // Dropped, not fatal: the robot still drives.
  const auto t = rig.engine().telemetry();
  QVERIFY2(!t->safeStop, t->stopReason.c_str());
  QVERIFY(t->commandedTwist.v > 0);
}

void TestRosbridgeRobot::undecodableStreamFaultsNamingTheTopic() {
  // A camera that only ever sends bad images: the camera goes stale with the reason.
  auto o = options();
  RosbridgeRig rig(openPlugin, o);
  rig.drive({0.1, 0.0});
  std::this_thread::sleep_for(100ms);
  auto* cam = rig.provider().cameras().at(0).get();
  const auto t0 = hardware::Time(0);
  QVERIFY(cam->grab(t0).image.cols == 320);
  rig.robot().setSilent(true);
  for (int i = 0; i < 12; ++i) {
    rig.robot().sendRaw(R"({"op": "publish", "topic": "/camera/image_raw/compressed", "msg":
      {"header": {"stamp": {"sec": 1, "nanosec": 0}, "frame_id": "camera"}, "format": "jpeg", "data": "AAAAAAAA"}})");
    std::this_thread::sleep_for(50ms);
  }
  QString msg;
  try {
    cam->grab(t0);
  } catch (const std::exception& e) {
    msg = e.what();
  }
  QVERIFY2(msg.contains("no image for camera pantilt on /camera/image_raw/compressed for"),
           qPrintable(msg));
  QVERIFY2(msg.contains("last problem: /camera/image_raw/compressed: msg.data: undecodable image"),
           qPrintable(msg));
}

void TestRosbridgeRobot::badSettingsAndNoServer() {
  // A bad field is named; a server that is not there is named with the timeout.
  QVERIFY2(errorOf(R"({"url": ")" + kWs + "127.0.0.1:9" +
                   R"(", "base": {"cmd_vel": "/x", "robot_cmd_timeout_s": 1}})")
               .contains("settings.base.cmd_vel: unknown setting"),
           "unknown field");
  const auto e = errorOf(R"({"url": ")" + kWs + "127.0.0.1:9" + R"(", "connect_timeout_ms": 300,
                            "base": {"robot_cmd_timeout_s": 0.5}})");
  QVERIFY2(e.contains("rosbridge ws://127.0.0.1:9: no connection (") &&
               e.contains("within 300 ms (settings.connect_timeout_ms)"),
           qPrintable(e));
  // A profile naming a plugin that is not installed.
  hardware::PluginRegistry registry({visnav::build_paths::pluginDir()});
  QString missing;
  try {
    registry.create("rosbridge2", "{}");
  } catch (const hardware::PluginError& err) {
    missing = err.what();
  }
  QVERIFY2(missing.contains("rosbridge2"), qPrintable(missing));
  // A server that answers but never sends odometry: named with the topic.
  FakeRobotOptions silentRobot;
  silentRobot.odometryTopic = "/wheel_odom";
  FakeRosbridgeRobot robot(silentRobot);
  const auto none = errorOf(R"({"url": ")" + robot.url() + R"(", "connect_timeout_ms": 300,
                               "base": {"robot_cmd_timeout_s": 0.5}})");
  QVERIFY2(none.contains("no odometry on /odom within 300 ms"), qPrintable(none));
}

QTEST_GUILESS_MAIN(TestRosbridgeRobot)
