#include "visnav/hardware/omni_mirror.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace visnav::hardware {

namespace {

[[noreturn]] void fail(const std::string& field, const std::string& what) {
  throw std::invalid_argument(field + ": " + what);
}

}  // namespace

cv::Mat OmniMirror::centred(const cv::Mat& frame) const {
  if (!centre) return frame;
  const int s = model.size;
  const double c = model.centre();  // where the model puts the disc's centre
  const cv::Point origin(int(std::lround((*centre)[0] - c)), int(std::lround((*centre)[1] - c)));
  cv::Mat out(s, s, frame.type(), cv::Scalar::all(0));
  const cv::Rect window = cv::Rect(origin, cv::Size(s, s)) & cv::Rect(0, 0, frame.cols, frame.rows);
  if (!window.empty()) frame(window).copyTo(out(window - origin));
  return out;
}

OmniMirror parseOmniMirror(const nlohmann::json& m, const std::string& path, OmniMirror mirror) {
  if (!m.is_object())
    fail(path, "expected an object {size, h, min_elevation_deg, max_elevation_deg, centre}");
  for (const auto& [key, value] : m.items())
    if (key != "size" && key != "h" && key != "min_elevation_deg" && key != "max_elevation_deg" &&
        key != "centre")
      fail(path + "." + key, "unknown setting");
  geometry::ParabolicOmniModel& omni = mirror.model;
  if (m.contains("size")) {
    const auto& v = m["size"];
    if (!v.is_number_integer() || v.get<long long>() < 16 || v.get<long long>() > 8192)
      fail(path + ".size", "expected an integer between 16 and 8192");
    omni.size = v.get<int>();
  }
  if (m.contains("h")) {
    const auto& v = m["h"];
    if (!v.is_number() || !std::isfinite(v.get<double>()) || !(v.get<double>() > 0.0))
      fail(path + ".h", "expected a number > 0 (pixels)");
    omni.h = v.get<double>();
  }
  for (const char* key : {"min_elevation_deg", "max_elevation_deg"}) {
    if (!m.contains(key)) continue;
    const auto& v = m[key];
    if (!v.is_number() || !(std::abs(v.get<double>()) < 89.0))
      fail(path + "." + key, "expected degrees in (-89, 89)");
    (std::string(key) == "min_elevation_deg" ? omni.minElevationDeg : omni.maxElevationDeg) =
        v.get<double>();
  }
  if (omni.minElevationDeg >= omni.maxElevationDeg)
    fail(path, "min_elevation_deg must be below max_elevation_deg");
  if (m.contains("centre")) {
    const auto& p = m["centre"];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number() ||
        !std::isfinite(p[0].get<double>()) || !std::isfinite(p[1].get<double>()) ||
        p[0].get<double>() < 0.0 || p[1].get<double>() < 0.0)
      fail(path + ".centre", "expected [x, y], pixels in the camera's image");
    mirror.centre = std::array<double, 2>{p[0].get<double>(), p[1].get<double>()};
  }
  return mirror;
}

}  // namespace visnav::hardware
