#include "json_format.h"

namespace visnav::recording::format {

using hardware::Time;
using nlohmann::json;

namespace {

[[noreturn]] void fail(const std::string& origin, const char* name, const char* what) {
  throw RecordingError(origin + ": field \"" + name + "\" " + what);
}

const json& field(const json& j, const char* name, const std::string& origin) {
  if (!j.is_object()) throw RecordingError(origin + ": expected a JSON object");
  const auto it = j.find(name);
  if (it == j.end()) fail(origin, name, "is missing");
  return *it;
}

json intrinsicsJson(const geometry::CameraIntrinsics& k) {
  return {{"width", k.width}, {"height", k.height},        {"fx", k.fx}, {"fy", k.fy}, {"cx", k.cx},
          {"cy", k.cy},       {"distortion", k.distortion}};
}

geometry::CameraIntrinsics intrinsicsFromJson(const json& j, const std::string& o) {
  geometry::CameraIntrinsics k;
  k.width = static_cast<int>(integer(j, "width", o));
  k.height = static_cast<int>(integer(j, "height", o));
  k.fx = number(j, "fx", o), k.fy = number(j, "fy", o);
  k.cx = number(j, "cx", o), k.cy = number(j, "cy", o);
  const auto& d = field(j, "distortion", o);
  if (!d.is_array() || d.size() != 5) fail(o, "distortion", "must hold 5 numbers");
  for (std::size_t i = 0; i < 5; ++i) {
    if (!d[i].is_number()) fail(o, "distortion", "must hold 5 numbers");
    k.distortion[i] = d[i].get<double>();
  }
  return k;
}

}  // namespace

Time time(const json& j, const char* name, const std::string& o) {
  // +-2^62 ns (146 years): room for the replay's time arithmetic without overflow.
  constexpr std::int64_t kLimit = std::int64_t(1) << 62;
  const auto ns = integer(j, name, o);
  if (ns > kLimit || ns < -kLimit) fail(o, name, "is out of range (|t| <= 2^62 ns)");
  return Time(ns);
}

double number(const json& j, const char* name, const std::string& origin) {
  const auto& v = field(j, name, origin);
  if (!v.is_number()) fail(origin, name, "is not a number");
  return v.get<double>();
}

std::int64_t integer(const json& j, const char* name, const std::string& origin) {
  const auto& v = field(j, name, origin);
  if (!v.is_number_integer()) fail(origin, name, "is not an integer");
  return v.get<std::int64_t>();
}

std::string text(const json& j, const char* name, const std::string& origin) {
  const auto& v = field(j, name, origin);
  if (!v.is_string()) fail(origin, name, "is not a string");
  return v.get<std::string>();
}

bool flag(const json& j, const char* name, const std::string& origin) {
  const auto& v = field(j, name, origin);
  if (!v.is_boolean()) fail(origin, name, "is not true or false");
  return v.get<bool>();
}

json toJson(const RecordingManifest& m) {
  json j;
  j["format"] = "visnav-recording";
  j["version"] = m.version;
  j["started_utc"] = m.startedUtc;
  j["clock"] = m.simulatedClock ? "simulated" : "wall";
  j["period_ns"] = m.period.count();
  json devices = json::object();
  if (m.baseName) {
    const auto& l = m.baseLimits;
    devices["base"] = {{"name", *m.baseName},
                       {"max_v", l.maxV},
                       {"max_omega", l.maxOmega},
                       {"max_wheel_speed", l.maxWheelSpeed},
                       {"max_wheel_accel", l.maxWheelAccel},
                       {"wheel_base", l.wheelBase}};
  }
  if (m.panTiltName) {
    const auto& l = m.panTiltLimits;
    devices["pantilt"] = {{"name", *m.panTiltName},        {"min_pan", l.minPan},
                          {"max_pan", l.maxPan},           {"min_tilt", l.minTilt},
                          {"max_tilt", l.maxTilt},         {"max_pan_rate", l.maxPanRate},
                          {"max_tilt_rate", l.maxTiltRate}};
  }
  devices["cameras"] = json::array();
  for (const auto& c : m.cameras) {
    json cj{{"name", c.name}};
    if (c.kind == hardware::CameraKind::Omnidirectional) {
      cj["kind"] = "omni";
      cj["omni"] = {{"size", c.omni.size},
                    {"h", c.omni.h},
                    {"min_elevation_deg", c.omni.minElevationDeg},
                    {"max_elevation_deg", c.omni.maxElevationDeg}};
    } else {
      cj["kind"] = "perspective";
      cj["intrinsics"] = intrinsicsJson(c.intrinsics);
    }
    devices["cameras"].push_back(cj);
  }
  j["devices"] = devices;
  j["run"] = json::parse(m.runJson.empty() ? "{}" : m.runJson);
  return j;
}

RecordingManifest manifestFromJson(const json& j, const std::string& o) {
  if (!j.is_object()) throw RecordingError(o + ": expected a JSON object");
  if (text(j, "format", o) != "visnav-recording")
    throw RecordingError(o + ": field \"format\" is not \"visnav-recording\"");
  RecordingManifest m;
  m.version = static_cast<int>(integer(j, "version", o));
  if (m.version != kFormatVersion)
    throw RecordingError(o + ": format version " + std::to_string(m.version) +
                         ", this VisNav reads version " + std::to_string(kFormatVersion));
  m.startedUtc = text(j, "started_utc", o);
  m.simulatedClock = text(j, "clock", o) == "simulated";
  m.period = time(j, "period_ns", o);
  if (m.period.count() < 0) fail(o, "period_ns", "is negative");
  const auto& d = field(j, "devices", o);
  if (d.contains("base")) {
    const auto& b = d["base"];
    const std::string bo = o + ": devices.base";
    m.baseName = text(b, "name", bo);
    m.baseLimits = {number(b, "max_v", bo), number(b, "max_omega", bo),
                    number(b, "max_wheel_speed", bo), number(b, "max_wheel_accel", bo),
                    number(b, "wheel_base", bo)};
  }
  if (d.contains("pantilt")) {
    const auto& p = d["pantilt"];
    const std::string po = o + ": devices.pantilt";
    m.panTiltName = text(p, "name", po);
    auto& l = m.panTiltLimits;
    l.minPan = number(p, "min_pan", po), l.maxPan = number(p, "max_pan", po);
    l.minTilt = number(p, "min_tilt", po), l.maxTilt = number(p, "max_tilt", po);
    l.maxPanRate = number(p, "max_pan_rate", po), l.maxTiltRate = number(p, "max_tilt_rate", po);
  }
  const auto& cams = field(d, "cameras", o + ": devices");
  if (!cams.is_array()) throw RecordingError(o + ": devices.cameras is not an array");
  for (std::size_t i = 0; i < cams.size(); ++i) {
    const std::string co = o + ": devices.cameras[" + std::to_string(i) + "]";
    CameraDescription c;
    c.name = text(cams[i], "name", co);
    const auto kind = text(cams[i], "kind", co);
    if (kind == "omni") {
      c.kind = hardware::CameraKind::Omnidirectional;
      const auto& w = field(cams[i], "omni", co);
      c.omni.size = static_cast<int>(integer(w, "size", co + ".omni"));
      c.omni.h = number(w, "h", co + ".omni");
      c.omni.minElevationDeg = number(w, "min_elevation_deg", co + ".omni");
      c.omni.maxElevationDeg = number(w, "max_elevation_deg", co + ".omni");
    } else if (kind == "perspective") {
      c.intrinsics = intrinsicsFromJson(field(cams[i], "intrinsics", co), co + ".intrinsics");
    } else {
      throw RecordingError(co + ": field \"kind\" is \"" + kind + "\" (perspective, omni)");
    }
    m.cameras.push_back(c);
  }
  m.runJson = j.contains("run") ? j["run"].dump() : "{}";
  return m;
}

json toJson(const OdometrySample& s) {
  const auto& d = s.odometry;
  return {{"type", "odometry"}, {"t", s.t.count()},       {"stamp", d.stamp.count()},
          {"x", d.pose.x},      {"z", d.pose.z},          {"theta", d.pose.theta},
          {"v", d.twist.v},     {"omega", d.twist.omega}, {"collision", d.collision}};
}

json toJson(const PanTiltSample& s) {
  return {{"type", "pantilt"},
          {"t", s.t.count()},
          {"stamp", s.state.stamp.count()},
          {"pan", s.state.pan},
          {"tilt", s.state.tilt}};
}

json toJson(const TwistCommand& s) {
  return {{"type", "twist"}, {"t", s.t.count()}, {"v", s.twist.v}, {"omega", s.twist.omega}};
}

json toJson(const RatesCommand& s) {
  return {{"type", "rates"}, {"t", s.t.count()}, {"pan", s.pan}, {"tilt", s.tilt}};
}

json toJson(const TelemetryLine& s) {
  return {{"type", "telemetry"},
          {"t", s.t.count()},
          {"cycle", s.cycle},
          {"source", s.source},
          {"v", s.twist.v},
          {"omega", s.twist.omega},
          {"drives_pantilt", s.drivesPanTilt},
          {"pan", s.pan},
          {"tilt", s.tilt}};
}

OdometrySample odometryFromJson(const json& j, const std::string& o) {
  OdometrySample s;
  s.t = time(j, "t", o);
  s.odometry.stamp = time(j, "stamp", o);
  s.odometry.pose = {number(j, "x", o), number(j, "z", o), number(j, "theta", o)};
  s.odometry.twist = {number(j, "v", o), number(j, "omega", o)};
  s.odometry.collision = flag(j, "collision", o);
  return s;
}

PanTiltSample panTiltFromJson(const json& j, const std::string& o) {
  PanTiltSample s;
  s.t = time(j, "t", o);
  s.state.stamp = time(j, "stamp", o);
  s.state.pan = number(j, "pan", o);
  s.state.tilt = number(j, "tilt", o);
  return s;
}

TwistCommand twistFromJson(const json& j, const std::string& o) {
  return {time(j, "t", o), {number(j, "v", o), number(j, "omega", o)}};
}

RatesCommand ratesFromJson(const json& j, const std::string& o) {
  return {time(j, "t", o), number(j, "pan", o), number(j, "tilt", o)};
}

TelemetryLine telemetryFromJson(const json& j, const std::string& o) {
  TelemetryLine s;
  s.t = time(j, "t", o);
  s.cycle = static_cast<std::uint64_t>(integer(j, "cycle", o));
  s.source = text(j, "source", o);
  s.twist = {number(j, "v", o), number(j, "omega", o)};
  s.drivesPanTilt = flag(j, "drives_pantilt", o);
  s.pan = number(j, "pan", o);
  s.tilt = number(j, "tilt", o);
  return s;
}

}  // namespace visnav::recording::format
