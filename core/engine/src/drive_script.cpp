#include "visnav/engine/drive_script.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

namespace visnav::engine {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

[[noreturn]] void fail(const std::string& source, const std::string& field,
                       const std::string& what) {
  throw DriveScriptError(source + ": " + field + ": " + what);
}

double number(const nlohmann::json& obj, const char* key, const std::string& source,
              const std::string& path, double fallback, double lo, double hi) {
  const auto it = obj.find(key);
  if (it == obj.end()) return fallback;
  const std::string field = path + "." + key;
  if (!it->is_number()) fail(source, field, "expected a number");
  const double v = it->get<double>();
  if (!std::isfinite(v) || v < lo || v > hi) {
    fail(source, field,
         "value " + it->dump() + " outside [" + std::to_string(lo) + ", " + std::to_string(hi) +
             "]");
  }
  return v;
}

}  // namespace

DriveScript DriveScript::parse(const std::string& text, const std::string& source) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range (1e99999)
    fail(source, "(syntax)", std::string("not valid JSON: ") + e.what());
  }
  if (!doc.is_object()) fail(source, "(top level)", "expected a JSON object");
  for (const auto& [key, value] : doc.items()) {
    if (key != "format" && key != "version" && key != "segments" && key != "description")
      fail(source, key, "unknown field");
  }
  // Compared as JSON values: a "format" that is not a string is just not ours (value<string>()
  // would throw type_error on it; found by fuzz_drive_script).
  if (!doc.contains("format") || doc["format"] != "visnav-drive-script")
    fail(source, "format", "expected \"visnav-drive-script\"");
  if (!doc.contains("version") || !doc["version"].is_number_integer())
    fail(source, "version", "expected an integer");
  if (doc["version"].get<int>() > 1)
    fail(source, "version",
         "version " + doc["version"].dump() + " is newer than this VisNav reads (1)");
  if (!doc.contains("segments") || !doc["segments"].is_array() || doc["segments"].empty())
    fail(source, "segments", "expected a non-empty array");
  DriveScript script;
  const auto& segs = doc["segments"];
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const std::string path = "segments[" + std::to_string(i) + "]";
    const auto& s = segs[i];
    if (!s.is_object()) fail(source, path, "expected an object");
    for (const auto& [key, value] : s.items()) {
      if (key != "duration" && key != "v" && key != "omega_deg" && key != "pan_rate_deg" &&
          key != "tilt_rate_deg" && key != "note")
        fail(source, path + "." + key, "unknown field");
    }
    if (!s.contains("duration")) fail(source, path + ".duration", "missing");
    DriveSegment seg;
    seg.duration = number(s, "duration", source, path, 0.0, 1e-3, 3600.0);
    seg.twist.v = number(s, "v", source, path, 0.0, -10.0, 10.0);
    seg.twist.omega = kDeg * number(s, "omega_deg", source, path, 0.0, -720.0, 720.0);
    seg.panRate = kDeg * number(s, "pan_rate_deg", source, path, 0.0, -720.0, 720.0);
    seg.tiltRate = kDeg * number(s, "tilt_rate_deg", source, path, 0.0, -720.0, 720.0);
    script.segments.push_back(seg);
  }
  return script;
}

DriveScript DriveScript::load(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw DriveScriptError(file.string() + ": cannot be read");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), file.string());
}

double DriveScript::duration() const {
  double d = 0.0;
  for (const auto& s : segments) d += s.duration;
  return d;
}

std::optional<DriveSegment> DriveScript::at(double t) const {
  if (t < 0.0) return std::nullopt;
  double start = 0.0;
  for (const auto& s : segments) {
    if (t < start + s.duration) return s;
    start += s.duration;
  }
  return std::nullopt;
}

}  // namespace visnav::engine
