#include "camera_settings.h"

#include <cctype>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "visnav/vision/calibration_file.h"

namespace visnav::cvcam {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& field, const std::string& what) {
  throw std::runtime_error("settings." + field + ": " + what);
}

double positive(const json& s, const char* key, double fallback) {
  if (!s.contains(key)) return fallback;
  if (!s[key].is_number() || !(s[key].get<double>() > 0.0)) fail(key, "expected a number > 0");
  return s[key].get<double>();
}

int positiveInt(const json& s, const char* key, int fallback) {
  if (!s.contains(key)) return fallback;
  if (!s[key].is_number_integer() || s[key].get<long long>() <= 0 ||
      s[key].get<long long>() > 16384)
    fail(key, "expected an integer between 1 and 16384");
  return s[key].get<int>();
}

bool allDigits(const std::string& t) {
  if (t.empty() || t.size() > 3) return false;
  for (char c : t)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

void parseMirror(const json& m, CameraSettings& c) {
  try {
    c.mirror = hardware::parseOmniMirror(m, "mirror", c.mirror);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("settings.") + e.what());
  }
  const auto& centre = c.mirror.centre;
  if (centre && ((*centre)[0] > c.width - 1 || (*centre)[1] > c.height - 1))
    fail("mirror.centre", "expected [x, y] pixels inside the " + std::to_string(c.width) + "x" +
                              std::to_string(c.height) + " image (settings.width, height)");
}

}  // namespace

CameraSettings parseCameraSettings(const std::string& text) {
  json s;
  try {
    s = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range (1e99999)
    throw std::runtime_error(std::string("settings: not JSON: ") + e.what());
  }
  if (!s.is_object()) throw std::runtime_error("settings: expected a JSON object");
  static const char* known[] = {"name", "kind", "source",   "width",       "height",
                                "fps",  "loop", "stale_ms", "calibration", "mirror"};
  for (const auto& [key, value] : s.items()) {
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (!ok) fail(key, "unknown setting");
  }
  CameraSettings c;
  if (s.contains("name")) {
    if (!s["name"].is_string() || s["name"].get<std::string>().empty())
      fail("name", "expected a non-empty string");
    c.name = s["name"].get<std::string>();
  }
  if (s.contains("kind")) {
    const auto k = s["kind"].is_string() ? s["kind"].get<std::string>() : "";
    if (k == "perspective")
      c.kind = hardware::CameraKind::Perspective;
    else if (k == "omni")
      c.kind = hardware::CameraKind::Omnidirectional;
    else
      fail("kind", "expected \"perspective\" or \"omni\"");
  }
  if (!s.contains("source") || !s["source"].is_string() || s["source"].get<std::string>().empty())
    fail("source",
         "expected a device index (\"0\"), a device path (/dev/video0), a video file or an image "
         "folder");
  c.source = s["source"].get<std::string>();
  namespace fs = std::filesystem;
  std::error_code ec;
  if (allDigits(c.source)) {
    c.sourceKind = SourceKind::Device;
    c.deviceIndex = std::stoi(c.source);
  } else if (c.source.rfind("/dev/", 0) == 0) {
    c.sourceKind = SourceKind::Device;
  } else if (fs::is_directory(c.source, ec)) {
    c.sourceKind = SourceKind::ImageFolder;
  } else if (fs::is_regular_file(c.source, ec)) {
    c.sourceKind = SourceKind::VideoFile;
  } else {
    fail("source", c.source + ": no such device, file or folder");
  }
  c.width = positiveInt(s, "width", c.width);
  c.height = positiveInt(s, "height", c.height);
  c.fps = positive(s, "fps", c.fps);
  c.staleMs = positive(s, "stale_ms", c.staleMs);
  if (s.contains("loop")) {
    if (!s["loop"].is_boolean()) fail("loop", "expected true or false");
    c.loop = s["loop"].get<bool>();
  }
  if (s.contains("mirror")) {
    if (c.kind != hardware::CameraKind::Omnidirectional)
      fail("mirror", "only for \"kind\": \"omni\"");
    parseMirror(s["mirror"], c);
  }
  if (s.contains("calibration")) {
    if (!s["calibration"].is_string())
      fail("calibration", "expected the path of a calibration file");
    c.calibration = s["calibration"].get<std::string>();
    // OpenCV calibration output or ROS camera_info; its errors name the file and the field.
    const auto cal = vision::loadCameraCalibration(*c.calibration);
    c.intrinsics = cal.intrinsics;
    c.width = cal.intrinsics.width;
    c.height = cal.intrinsics.height;
  } else if (c.kind == hardware::CameraKind::Perspective) {
    fail("calibration",
         "a perspective camera needs its calibration file (OpenCV YAML/XML or ROS camera_info)");
  }
  return c;
}

}  // namespace visnav::cvcam
