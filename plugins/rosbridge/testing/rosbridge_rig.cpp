#include "rosbridge_rig.h"

#include <nlohmann/json.hpp>
#include <stdexcept>

namespace visnav::rosbridge {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

std::string RosbridgeRig::settingsJson(const std::string& url, const RigOptions& o) {
  nlohmann::json s{{"url", url},
                   {"ros_version", o.robot.version == RosVersion::Ros1 ? 1 : 2},
                   {"connect_timeout_ms", 3000},
                   {"reconnect_min_ms", o.reconnectMinMs},
                   {"reconnect_max_ms", 1000},
                   {"base",
                    {{"odometry_topic", o.robot.odometryTopic},
                     {"cmd_vel_topic", o.robot.cmdVelTopic},
                     {"silence_ms", o.silenceMs},
                     {"robot_cmd_timeout_s", o.robot.cmdTimeoutS}}},
                   {"pantilt",
                    {{"joint_states_topic", o.robot.jointStatesTopic},
                     {"command_topic", o.robot.panTiltCommandTopic},
                     {"silence_ms", o.panTiltSilenceMs},
                     {"robot_cmd_timeout_s", 0.5}}}};
  if (o.robot.imageHz > 0)
    s["cameras"] = {{{"name", "pantilt"},
                     {"topic", o.robot.imageTopic},
                     {"frame_id", o.robot.cameraFrame},
                     {"calibration", o.calibration.string()}}};
  return s.dump();
}

RosbridgeRig::RosbridgeRig(const Open& open, RigOptions options)
    : options_(std::move(options)), robot_(std::make_unique<FakeRosbridgeRobot>(options_.robot)) {
  provider_ = open(settingsJson(robot_->url(), options_));
  engine::EngineConfig config;
  config.period = options_.period;
  engine_ = std::make_unique<engine::Engine>(config, std::make_shared<hardware::WallClock>(),
                                             engine::DeviceSet::fromProvider(provider_));
  engine_->start();
  driver_ = std::thread([this] {
    while (!stop_.load()) {
      const double v = v_.load(), w = omega_.load();
      if (v != 0 || w != 0) engine_->post(engine::AutonomousMotion{{v, w}, false, 0, 0, "rig"});
      std::this_thread::sleep_for(20ms);
    }
  });
}

RosbridgeRig::~RosbridgeRig() {
  stop_.store(true);
  driver_.join();
  engine_->stop();
  engine_.reset();
  provider_.reset();
  robot_.reset();
}

void RosbridgeRig::drive(const geometry::Twist2D& twist) {
  v_.store(twist.v);
  omega_.store(twist.omega);
}

std::shared_ptr<const engine::Telemetry> RosbridgeRig::waitFor(
    const std::function<bool(const engine::Telemetry&)>& done, const char* what) {
  const auto until = Clock::now() + 3s;
  while (Clock::now() < until) {
    auto t = engine_->telemetry();
    if (done(*t)) return t;
    std::this_thread::sleep_for(500us);
  }
  throw std::runtime_error(std::string("rosbridge rig: timed out waiting for ") + what);
}

Injection RosbridgeRig::inject(LinkFault fault) {
  Injection out;
  auto moving = [](const engine::Telemetry& t) { return !t.safeStop && t.commandedTwist.v != 0; };
  // A stop before the fault (a late stream on a loaded machine) is counted and resumed.
  for (int i = 0; i < 5; ++i) {
    const auto t = waitFor([&](const engine::Telemetry& t) { return moving(t) || t.safeStop; },
                           "the robot to move before the fault");
    if (!t->safeStop) break;
    ++out.spuriousStops;
    out.spuriousReason = t->stopReason;
    std::this_thread::sleep_for(100ms);
    engine_->post(engine::Resume{});
    std::this_thread::sleep_for(50ms);
  }
  waitFor(moving, "the robot to move before the fault");
  const int connectionsBefore = robot_->connections();
  Clock::time_point quietFrom;  // from here on the robot must get no motion command until Resume
  auto stopped = [](const engine::Telemetry& t) {
    return t.safeStop && t.commandedTwist.v == 0 && t.commandedTwist.omega == 0;
  };
  if (fault == LinkFault::Drop) {
    const auto t0 = Clock::now();
    robot_->dropConnections(true);
    const auto t = waitFor(stopped, "zero commands after the connection dropped");
    out.stopMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    out.reason = t->stopReason;
    robot_->acceptConnections();
    const auto until = Clock::now() + 3s;
    while (robot_->connections() == connectionsBefore || robot_->subscribed().empty()) {
      if (Clock::now() > until) throw std::runtime_error("rosbridge rig: no reconnection");
      std::this_thread::sleep_for(1ms);
    }
    quietFrom = Clock::now();
  } else {
    robot_->setSilent(true);
    // The watchdog listens to the odometry: its last message starts the silence. (The robot's last
    // message of any topic can be an image or joint state sent up to one odometry period later.)
    const auto t0 = robot_->lastSent(options_.robot.odometryTopic);
    const auto t = waitFor(stopped, "zero commands after the robot went silent");
    const auto until = Clock::now() + 3s;
    std::optional<Clock::time_point> zeroAt;
    while (!(zeroAt = robot_->zeroCommandSince(t0))) {
      if (Clock::now() > until)
        throw std::runtime_error("rosbridge rig: no zero twist at the robot");
      std::this_thread::sleep_for(500us);
    }
    out.stopMs = std::chrono::duration<double, std::milli>(*zeroAt - t0).count();
    quietFrom = *zeroAt;
    out.reason = t->stopReason;
    robot_->setSilent(false);
  }
  // Data flows again; without the operator's Resume the engine must stay stopped.
  std::this_thread::sleep_for(150ms);
  const auto held = engine_->telemetry();
  out.heldUntilResume =
      held->safeStop && held->commandedTwist.v == 0 && !robot_->motionCommandSince(quietFrom);
  engine_->post(engine::Resume{});
  waitFor(moving, "the robot to move after Resume");
  out.resumed = true;
  return out;
}

}  // namespace visnav::rosbridge
