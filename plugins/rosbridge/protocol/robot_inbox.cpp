#include "robot_inbox.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace visnav::rosbridge {
namespace {

/// ROS 1 frame ids may carry a leading slash ("/odom"); ROS 2's never do.
std::string bareFrame(const std::string& f) {
  return !f.empty() && f[0] == '/' ? f.substr(1) : f;
}

std::string ms(double seconds) {
  return std::to_string(std::lround(seconds * 1000)) + " ms";
}

}  // namespace

RobotInbox::RobotInbox(RosbridgeSettings settings)
    : settings_(std::move(settings)), images_(settings_.cameras.size()) {}

std::vector<Subscription> RobotInbox::subscriptions() const {
  std::vector<Subscription> subs;
  const auto v = settings_.rosVersion;
  if (settings_.base)
    subs.push_back({settings_.base->odometryTopic, rosType("nav_msgs", "Odometry", v),
                    static_cast<int>(settings_.base->odometryThrottleMs)});
  if (settings_.panTilt)
    subs.push_back(
        {settings_.panTilt->jointStatesTopic, rosType("sensor_msgs", "JointState", v), 0});
  for (const auto& c : settings_.cameras)
    subs.push_back({c.topic, rosType("sensor_msgs", c.compressed ? "CompressedImage" : "Image", v),
                    static_cast<int>(c.throttleMs)});
  return subs;
}

SteadyTime RobotInbox::acquisition(const Header& header, WallTime wallNow, SteadyTime steadyNow,
                                   const std::string& topic, std::string& problem) const {
  if (settings_.stamps == StampSource::Arrival) return steadyNow;
  const double now = std::chrono::duration<double>(wallNow.time_since_epoch()).count();
  const double latency = now - header.stamp;
  const double limit = settings_.maxLatencyMs / 1000.0;
  if (latency > limit || latency < -limit) {
    problem = topic + ": msg.header.stamp: " + ms(std::abs(latency)) +
              (latency > 0 ? " behind" : " ahead of") + " the local clock (limit " + ms(limit) +
              ", settings.max_latency_ms): are the robot's and this computer's clocks "
              "synchronised? (or set \"stamps\": \"arrival\"); stamped on arrival";
    return steadyNow;
  }
  // A stamp slightly ahead (clock offset below the limit) counts as no latency.
  return steadyNow - std::chrono::duration_cast<SteadyTime::duration>(
                         std::chrono::duration<double>(std::max(0.0, latency)));
}

std::string RobotInbox::receive(const std::string& text, WallTime wallNow, SteadyTime steadyNow) {
  nlohmann::json doc;
  Incoming in;
  try {
    in = parseIncoming(text, doc);
  } catch (const ProtocolError& e) {
    return e.what();
  }
  if (in.kind == Incoming::Kind::Status) return "server status " + in.level + ": " + in.text;
  if (in.kind == Incoming::Kind::Other)
    return "message: unknown op \"" + in.op + "\" (VisNav handles publish and status)";
  std::string problem;
  try {
    problem = receiveOnTopic(in, wallNow, steadyNow);
  } catch (const ProtocolError& e) {
    problem = e.what();
  }
  std::lock_guard lock(mutex_);
  for (auto& [topic, last] : problems_)
    if (topic == in.topic) {
      if (!problem.empty()) last = problem;
      return problem;
    }
  if (!problem.empty() && problems_.size() < 64) problems_.emplace_back(in.topic, problem);
  return problem;
}

std::string RobotInbox::receiveOnTopic(const Incoming& in, WallTime wallNow, SteadyTime steadyNow) {
  std::string problem;
  const auto& topic = in.topic;
  if (settings_.base && topic == settings_.base->odometryTopic) {
    auto odo = parseOdometry(*in.msg, topic);
    if (bareFrame(odo.header.frameId) != bareFrame(settings_.base->odomFrame))
      return topic + ": msg.header.frame_id: \"" + odo.header.frameId + "\", expected \"" +
             settings_.base->odomFrame + "\" (settings.base.odom_frame)";
    if (bareFrame(odo.childFrameId) != bareFrame(settings_.base->baseFrame))
      return topic + ": msg.child_frame_id: \"" + odo.childFrameId + "\", expected \"" +
             settings_.base->baseFrame + "\" (settings.base.base_frame)";
    const auto acquired = acquisition(odo.header, wallNow, steadyNow, topic, problem);
    std::lock_guard lock(mutex_);
    odometry_ = Timed<OdometrySample>{std::move(odo), acquired, steadyNow, ++sequence_};
    return problem;
  }
  if (settings_.panTilt && topic == settings_.panTilt->jointStatesTopic) {
    const auto joints =
        parseJointState(*in.msg, topic, settings_.panTilt->panJoint, settings_.panTilt->tiltJoint);
    if (!joints.pan && !joints.tilt) return "";  // other joints of the robot
    const auto acquired = acquisition(joints.header, wallNow, steadyNow, topic, problem);
    std::lock_guard lock(mutex_);
    if (joints.pan) joints_.pan = *joints.pan, havePan_ = true;
    if (joints.tilt) joints_.tilt = *joints.tilt, haveTilt_ = true;
    if (havePan_ && haveTilt_)
      panTilt_ = Timed<PanTiltSample>{joints_, acquired, steadyNow, ++sequence_};
    return problem;
  }
  for (std::size_t i = 0; i < settings_.cameras.size(); ++i) {
    const auto& cam = settings_.cameras[i];
    if (topic != cam.topic) continue;
    auto img =
        cam.compressed ? parseCompressedImage(*in.msg, topic) : parseRawImage(*in.msg, topic);
    if (!cam.frameId.empty() && bareFrame(img.header.frameId) != bareFrame(cam.frameId))
      return topic + ": msg.header.frame_id: \"" + img.header.frameId + "\", expected \"" +
             cam.frameId + "\" (settings.cameras[" + std::to_string(i) + "].frame_id)";
    const bool perspective = cam.kind == hardware::CameraKind::Perspective;
    const auto size = [](const cv::Mat& m) {
      return std::to_string(m.cols) + "x" + std::to_string(m.rows);
    };
    if (!perspective && cam.mirror.centre) {
      // The robot's full camera frame: it must hold the mirror's centre; cropped around it.
      const auto [cx, cy] = *cam.mirror.centre;
      if (cx > img.bgr.cols - 1 || cy > img.bgr.rows - 1)
        return topic + ": image " + size(img.bgr) + " does not hold the mirror centre (" +
               std::to_string(cx) + ", " + std::to_string(cy) + ") of camera " + cam.name +
               " (settings.cameras[" + std::to_string(i) + "].mirror.centre)";
      img.bgr = cam.mirror.centred(img.bgr);
    }
    const int w = perspective ? cam.intrinsics.width : cam.mirror.model.size;
    const int h = perspective ? cam.intrinsics.height : cam.mirror.model.size;
    if (img.bgr.cols != w || img.bgr.rows != h)
      return topic + ": image " + size(img.bgr) + ", but camera " + cam.name + " expects " +
             std::to_string(w) + "x" + std::to_string(h);
    const auto acquired = acquisition(img.header, wallNow, steadyNow, topic, problem);
    std::lock_guard lock(mutex_);
    images_[i] = Timed<cv::Mat>{std::move(img.bgr), acquired, steadyNow, ++sequence_};
    return problem;
  }
  return topic + ": a message on a topic VisNav did not subscribe to";
}

std::optional<Timed<OdometrySample>> RobotInbox::odometry() const {
  std::lock_guard lock(mutex_);
  return odometry_;
}

std::optional<Timed<PanTiltSample>> RobotInbox::panTilt() const {
  std::lock_guard lock(mutex_);
  return panTilt_;
}

std::optional<Timed<cv::Mat>> RobotInbox::image(std::size_t camera) const {
  std::lock_guard lock(mutex_);
  return camera < images_.size() ? images_[camera] : std::nullopt;
}

std::string RobotInbox::problem(const std::string& topic) const {
  std::lock_guard lock(mutex_);
  for (const auto& [t, last] : problems_)
    if (t == topic) return last;
  return "";
}

}  // namespace visnav::rosbridge
