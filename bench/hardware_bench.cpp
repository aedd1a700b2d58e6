#include "hardware_bench.h"

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <thread>

#include "app_paths.h"
#include "base64.h"
#include "bench_machine.h"
#include "recorded_corridor.h"
#include "rosbridge_rig.h"
#include "visnav/hardware/plugin_registry.h"

namespace visnav::bench {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

double ms(Clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

nlohmann::json stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  auto q = [&](double p) {
    return v[std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(p * v.size())) - 1)];
  };
  return {{"n", v.size()}, {"median", q(0.5)}, {"p99", q(0.99)}, {"max", v.back()}};
}

/// A camera_info file for the fake robot's image size, in a folder of its own.
fs::path writeCalibration(const fs::path& dir, int w, int h) {
  fs::create_directories(dir);
  const auto file = dir / "camera.yaml";
  std::ofstream(file) << "image_width: " << w << "\nimage_height: " << h
                      << "\ncamera_matrix:\n  rows: 3\n  cols: 3\n  data: [300, 0, " << w / 2.0
                      << ", 0, 300, " << h / 2.0
                      << ", 0, 0, 1]\ndistortion_model: plumb_bob\ndistortion_coefficients:\n"
                         "  rows: 1\n  cols: 5\n  data: [0, 0, 0, 0, 0]\n";
  return file;
}

hardware::ProviderHandle openRosbridge(const std::string& settings) {
  return hardware::PluginRegistry::withDefaultPath().create("rosbridge", settings);
}

/// Command a new speed, wait until the robot's odometry reports it back.
nlohmann::json roundtrip(const HardwareBenchOptions& o, rosbridge::RigOptions rig) {
  rig.silenceMs = 500;  // no stop measured here
  rosbridge::FakeRosbridgeRobot robot(rig.robot);
  auto provider = openRosbridge(rosbridge::RosbridgeRig::settingsJson(robot.url(), rig));
  auto base = provider->mobileBase();
  std::vector<double> times;
  for (int i = 0; i < o.roundtrips; ++i) {
    const double v = 0.01 * (1 + i % 20);
    const auto t0 = Clock::now();
    base->setTwist({v, 0}, hardware::Time(0));
    while (base->readOdometry(hardware::Time(0)).twist.v != v) {
      if (Clock::now() - t0 > 2s) throw std::runtime_error("bench hardware: no odometry echo");
      std::this_thread::sleep_for(100us);
    }
    times.push_back(ms(Clock::now() - t0));
    std::this_thread::sleep_for(5ms);
  }
  base->setTwist({}, hardware::Time(0));
  return stats(times);
}

/// Parse and decode a 640x480 CompressedImage message (JSON, base64, JPEG).
nlohmann::json decode(const HardwareBenchOptions& o, std::size_t& bytes) {
  cv::Mat img(480, 640, CV_8UC3);
  cv::RNG rng(7);
  rng.fill(img, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(img, img, {0, 0}, 3);  // camera-like texture, not white noise
  std::vector<std::uint8_t> jpeg;
  cv::imencode(".jpg", img, jpeg);
  bytes = jpeg.size();
  const auto text = rosbridge::publishOp(
      "/camera/image_raw/compressed",
      rosbridge::compressedImageMsg(rosbridge::base64Encode(jpeg.data(), jpeg.size()), "jpeg", 1.0,
                                    "camera", rosbridge::RosVersion::Ros2));
  std::vector<double> times;
  for (int i = 0; i < o.decodes; ++i) {
    const auto t0 = Clock::now();
    nlohmann::json doc;
    const auto in = rosbridge::parseIncoming(text, doc);
    const auto s = rosbridge::parseCompressedImage(*in.msg, in.topic);
    times.push_back(ms(Clock::now() - t0));
    if (s.bgr.cols != 640) throw std::runtime_error("bench hardware: decode failed");
  }
  return stats(times);
}

/// Record a corridor-centering run of the rendered simulator, then replay it in lock-step at
/// full speed: frames per second through perception and the controller (PNG decoding included).
nlohmann::json replay(const HardwareBenchOptions& o, const fs::path& dir) {
  CorridorRecordOptions ro;
  ro.folder = dir / "recording";
  ro.paths = {app::defaultWorldFile(), app::resourceDir() / "textures", dir};
  ro.seconds = o.replaySeconds;
  const auto recorded = recordCorridorRun(ro);
  CorridorReplayOptions po;
  po.folder = ro.folder;
  const auto r = replayCorridorRun(po);
  if (!r.stopReason.empty()) throw std::runtime_error("bench hardware: replay: " + r.stopReason);
  auto j = toJson(r);
  j["recorded_s"] = o.replaySeconds;
  j["recording_bytes"] = recorded["bytes"];
  // The pinned image sizes: those of the recording's cameras (the simulator's defaults).
  const auto rec = recording::Recording::open(ro.folder);
  nlohmann::json images = nlohmann::json::object();
  for (const auto& c : rec->manifest().cameras) {
    const bool omni = c.kind == hardware::CameraKind::Omnidirectional;
    const int w = omni ? c.omni.size : c.intrinsics.width;
    const int h = omni ? c.omni.size : c.intrinsics.height;
    images[c.name] = std::to_string(w) + "x" + std::to_string(h) + " BGR8 PNG";
  }
  j["images"] = images;
  j["frames_recorded"] = rec->frameCount();
  j["reproduced"] = r.commands.maxAbs() <= 1e-9 && r.layerMismatches == 0;
  return j;
}

}  // namespace

nlohmann::json runHardwareBench(const HardwareBenchOptions& o) {
  rosbridge::RigOptions rig;
  const auto dir =
      fs::temp_directory_path() / ("visnav-bench-hardware-" + std::to_string(getpid()));
  rig.calibration = writeCalibration(dir, rig.robot.imageWidth, rig.robot.imageHeight);
  nlohmann::json out;
  out["suite"] = "hardware";
  out["rosbridge_roundtrip"] = roundtrip(o, rig);
  out["rosbridge_roundtrip_ms"] = out["rosbridge_roundtrip"]["median"];
  std::size_t bytes = 0;
  out["image_decode"] = decode(o, bytes);
  out["image_decode_ms"] = out["image_decode"]["median"];
  out["image_decode_jpeg_bytes"] = bytes;
  std::vector<double> drop, silence, all;
  int held = 0, spurious = 0;
  {
    rosbridge::RosbridgeRig r(openRosbridge, rig);
    r.drive({0.2, 0.0});
    for (int i = 0; i < o.injections; ++i) {
      const auto fault = i % 2 ? rosbridge::LinkFault::Silence : rosbridge::LinkFault::Drop;
      const auto result = r.inject(fault);
      (fault == rosbridge::LinkFault::Drop ? drop : silence).push_back(result.stopMs);
      all.push_back(result.stopMs);
      held += result.heldUntilResume ? 1 : 0;
      spurious += result.spuriousStops;
    }
  }
  out["safe_stop"] = stats(all);
  out["safe_stop_ms"] = out["safe_stop"]["p99"];
  if (!drop.empty()) out["safe_stop_dropped"] = stats(drop);
  if (!silence.empty()) out["safe_stop_silent"] = stats(silence);
  out["stopped_until_resume"] = held;
  out["injections"] = o.injections;
  out["stops_before_an_injection"] = spurious;  // a stream later than silence_ms under load
  out["replay"] = replay(o, dir);
  out["replay_fps"] = out["replay"]["replay_fps"];
  fs::remove_all(dir);
  out["conditions"] = {{"odometry_hz", rig.robot.odometryHz},
                       {"image_hz", rig.robot.imageHz},
                       {"image", std::to_string(rig.robot.imageWidth) + "x" +
                                     std::to_string(rig.robot.imageHeight) + " jpeg"},
                       {"silence_ms", rig.silenceMs},
                       {"engine_period_ms", ms(rig.period)},
                       {"transport", "loopback websocket, fake robot in process"}};
  addProvenance(out);
  return out;
}

std::vector<std::string> checkHardwareBench(nlohmann::json& out) {
  std::vector<std::string> failed;
  const bool stopOk = out["safe_stop_ms"].get<double>() <= 100.0;
  const bool heldOk = out["stopped_until_resume"].get<int>() == out["injections"].get<int>();
  if (!stopOk) failed.push_back("safe_stop_ms (p99) <= 100");
  if (!heldOk) failed.push_back("stopped until Resume after every injection");
  const bool replayOk = out["replay"]["reproduced"].get<bool>();
  if (!replayOk) failed.push_back("replay reproduces the recorded commands within 1e-9");
  out["checks"] = {{"safe_stop_ms_p99_le_100", stopOk},
                   {"stopped_until_resume", heldOk},
                   {"replay_reproduced", replayOk}};
  return failed;
}

}  // namespace visnav::bench
