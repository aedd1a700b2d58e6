// Reads the world file format of docs/world-format.md into World. The file is untrusted: every
// field is type- and range-checked and unknown fields are refused, so typos do not go unnoticed.

#include "visnav/sim/world_loader.h"

#include <cstdint>
#include <fstream>
#include <numbers>
#include <sstream>

#include "json_fields.h"

namespace visnav::sim {

WorldError::WorldError(const std::filesystem::path& file, const std::string& field,
                       const std::string& what)
    : std::runtime_error(file.string() + ": " + (field.empty() ? "" : field + ": ") + what),
      field_(field) {}

namespace {

using json_fields::nonNegative;
using json_fields::Object;
using json_fields::positive;
using json_fields::Value;

constexpr int kFormatVersion = 1;
constexpr std::size_t kMaxLights = 8;  // the renderer's fixed light count
constexpr std::uintmax_t kMaxFileBytes = 16u << 20;

double radians(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}

/// "file.jpg", [r, g, b] or {"texture", "colour", "tile"}; textures must exist in textureDir.
Material parseMaterial(const Value& v, const std::filesystem::path& textureDir) {
  Material m;
  if (v.json().is_array()) {
    m.colour = v.colour();
    return m;
  }
  if (!v.json().is_string() && !v.json().is_object())
    v.fail(std::string("expected a texture file name, a colour [r, g, b] or an object {texture, "
                       "colour, tile}, got ") +
           v.json().type_name());
  std::string texturePath = v.path();
  if (v.json().is_string()) {
    m.texture = v.string();
  } else {
    Object o(v);
    m.texture = o.string("texture", "");
    texturePath = json_fields::join(v.path(), "texture");
    m.colour = o.colour("colour", m.colour);
    m.textureTile_m = o.number("tile", 0.0, nonNegative, "a tile size >= 0 m");
    o.finish();
  }
  if (m.texture.empty()) return m;
  const std::filesystem::path rel(m.texture);
  const auto fail = [&](const std::string& what) { throw WorldError(v.file(), texturePath, what); };
  if (rel.is_absolute() || *rel.lexically_normal().begin() == "..")
    fail("texture '" + m.texture + "' must be a path inside the texture directory");
  if (!std::filesystem::is_regular_file(textureDir / rel))
    fail("texture file '" + m.texture + "' not found in " + textureDir.string());
  return m;
}

Material material(Object& o, const std::string& key, const std::filesystem::path& textureDir,
                  Material fallback = {}) {
  o.optional(key, [&](const Value& v) { fallback = parseMaterial(v, textureDir); });
  return fallback;
}

template <class T, class Parse>
std::vector<T> list(Object& top, const std::string& key, Parse parse) {
  std::vector<T> out;
  top.optional(key, [&](const Value& v) {
    for (const Value& item : v.array()) {
      Object o(item);
      out.push_back(parse(o));
      o.finish();
    }
  });
  return out;
}

Wall parseWall(Object& o, const std::filesystem::path& dir) {
  Wall w;
  w.a = o.requiredVec2("a");
  w.b = o.requiredVec2("b");
  if ((w.b - w.a).norm() < 1e-6) o.fail("b", "a wall needs two different end points");
  w.height = o.number("height", w.height, positive, "a height > 0 m");
  w.thickness = o.number("thickness", w.thickness, positive, "a thickness > 0 m");
  w.material = material(o, "material", dir);
  return w;
}

Door parseDoor(Object& o, const std::filesystem::path& dir) {
  Door d;
  d.name = o.string("name", "");
  d.a = o.requiredVec2("a");
  d.b = o.requiredVec2("b");
  if ((d.b - d.a).norm() <= 0.3)
    o.fail("b", "a door must be wider than 0.3 m (|b - a| is the door width)");
  d.height = o.number("height", d.height, positive, "a height > 0 m");
  d.open = o.boolean("open", d.open);
  d.material = material(o, "material", dir);
  d.frame = material(o, "frame", dir);
  return d;
}

Poster parsePoster(Object& o, const std::filesystem::path& dir) {
  Poster p;
  p.a = o.requiredVec2("a");
  p.b = o.requiredVec2("b");
  if ((p.b - p.a).norm() < 1e-6) o.fail("b", "a poster needs two different end points");
  p.bottom = o.number("bottom", p.bottom, nonNegative, "a height >= 0 m");
  p.top = o.number("top", p.top);
  if (p.top <= p.bottom) o.fail("top", "the top must be above the bottom");
  p.material = material(o, "material", dir);
  return p;
}

Box parseBox(Object& o, const std::filesystem::path& dir) {
  Box b;
  b.name = o.string("name", "");
  b.centre = o.requiredVec2("centre");
  b.size = o.requiredVec2("size");
  if (b.size.minCoeff() <= 0) o.fail("size", "both extents must be > 0 m");
  b.yaw = radians(o.number("yaw_deg", 0.0));
  b.bottom = o.number("bottom", b.bottom, nonNegative, "a height >= 0 m");
  b.height = o.number("height", b.height, positive, "a height > 0 m");
  b.material = material(o, "material", dir);
  b.faceAtlas = o.boolean("face_atlas", false);
  return b;
}

Cylinder parseCylinder(Object& o, const std::filesystem::path& dir) {
  Cylinder c;
  c.name = o.string("name", "");
  c.centre = o.requiredVec2("centre");
  c.radius = o.number("radius", c.radius, positive, "a radius > 0 m");
  c.height = o.number("height", c.height, positive, "a height > 0 m");
  c.material = material(o, "material", dir);
  return c;
}

Sphere parseSphere(Object& o, const std::filesystem::path& dir) {
  Sphere s;
  s.name = o.string("name", "");
  s.centre = o.required("centre").vec3();
  s.radius = o.number("radius", s.radius, positive, "a radius > 0 m");
  s.material = material(o, "material", dir);
  return s;
}

Panorama parsePanorama(Object& o, const std::filesystem::path& dir) {
  Panorama p;
  p.name = o.string("name", "");
  p.centre = o.requiredVec2("centre");
  p.radius = o.number("radius", p.radius, positive, "a radius > 0 m");
  p.bottom = o.number("bottom", p.bottom);
  p.top = o.number("top", p.top);
  if (!(p.top > p.bottom)) o.fail("top", "must be above bottom");
  p.fromDeg = o.number("from_deg", p.fromDeg);
  p.toDeg = o.number("to_deg", p.toDeg);
  if (!(p.toDeg > p.fromDeg) || p.toDeg - p.fromDeg > 360.0)
    o.fail("to_deg", "must lie above from_deg, by at most 360 deg");
  p.material = material(o, "material", dir);
  return p;
}

DockingStation parseDock(Object& o, const std::filesystem::path& dir) {
  DockingStation d;
  d.centre = o.requiredVec2("centre");
  d.yaw = radians(o.number("yaw_deg", 0.0));
  o.optional("size", [&](const Value& v) { d.size = v.vec2(); });
  if (d.size.minCoeff() <= 0) o.fail("size", "both extents must be > 0 m");
  d.height = o.number("height", d.height, positive, "a height > 0 m");
  d.markerRadius = o.number("marker_radius", d.markerRadius, positive, "a radius > 0 m");
  const Value markers = o.required("markers");
  for (const Value& m : markers.array()) {
    d.markers.push_back(m.vec2());
    const Eigen::Vector2d reach = (d.markers.back().cwiseAbs().array() + d.markerRadius).matrix();
    if (reach.x() > 0.5 * d.size.x() || reach.y() > 0.5 * d.height)
      m.fail("the marker does not fit on the front face (size[0] x height)");
  }
  if (d.markers.empty()) markers.fail("a docking station needs at least one marker");
  d.material = material(o, "material", dir);
  return d;
}

Light parseLight(Object& o) {
  Light l;
  l.name = o.string("name", "");
  l.position = o.required("position").vec3();
  l.colour = o.colour("colour", l.colour);
  l.intensity =
      static_cast<float>(o.number("intensity", l.intensity, nonNegative, "an intensity >= 0"));
  return l;
}

void parsePanTilt(Object& o, RobotConfig& r) {
  r.panTiltHeight = o.number("height", r.panTiltHeight, nonNegative, "a height >= 0 m");
  r.panTiltForward = o.number("forward", r.panTiltForward);
  const auto deg = [&](const char* key, double fallbackRad) {
    return o.has(key) ? radians(o.number(key, 0.0)) : fallbackRad;
  };
  r.minPan = deg("min_pan_deg", r.minPan);
  r.maxPan = deg("max_pan_deg", r.maxPan);
  r.minTilt = deg("min_tilt_deg", r.minTilt);
  r.maxTilt = deg("max_tilt_deg", r.maxTilt);
  if (r.minPan >= r.maxPan) o.fail("max_pan_deg", "max_pan_deg must be above min_pan_deg");
  if (r.minPan < -std::numbers::pi || r.maxPan > std::numbers::pi)
    o.fail("max_pan_deg", "the pan range must lie within -180..180 deg");
  if (r.minTilt >= r.maxTilt) o.fail("max_tilt_deg", "max_tilt_deg must be above min_tilt_deg");
  if (r.minTilt < -std::numbers::pi / 2 || r.maxTilt > std::numbers::pi / 2)
    o.fail("max_tilt_deg", "the tilt range must lie within -90..90 deg");
  r.maxPanRate = deg("max_pan_rate_deg", r.maxPanRate);
  r.maxTiltRate = deg("max_tilt_rate_deg", r.maxTiltRate);
  if (r.maxPanRate <= 0) o.fail("max_pan_rate_deg", "expected a rate > 0 deg/s");
  if (r.maxTiltRate <= 0) o.fail("max_tilt_rate_deg", "expected a rate > 0 deg/s");
}

void parsePerspective(Object& o, geometry::CameraIntrinsics& k) {
  o.optional("width", [&](const Value& v) { k.width = v.integer(16, 4096); });
  o.optional("height", [&](const Value& v) { k.height = v.integer(16, 4096); });
  k.fx = o.number("fx", k.fx, positive, "a focal length > 0 px");
  k.fy = o.number("fy", k.fy, positive, "a focal length > 0 px");
  k.cx = o.number("cx", k.cx, nonNegative, "a principal point >= 0 px");
  k.cy = o.number("cy", k.cy, nonNegative, "a principal point >= 0 px");
  if (k.cx > k.width) o.fail("cx", "the principal point must lie inside the image");
  if (k.cy > k.height) o.fail("cy", "the principal point must lie inside the image");
  o.optional("distortion", [&](const Value& v) {
    const auto d = v.array();
    if (d.size() != 5) v.fail("expected five numbers [k1, k2, p1, p2, k3]");
    for (std::size_t i = 0; i < 5; ++i) k.distortion[i] = d[i].number();
  });
}

void parseOmni(Object& o, RobotConfig& r) {
  auto& m = r.omni;
  o.optional("size", [&](const Value& v) { m.size = v.integer(16, 4096); });
  m.h = o.number("h", m.h, positive, "a mirror parameter > 0 px");
  m.minElevationDeg = o.number("min_elevation_deg", m.minElevationDeg);
  m.maxElevationDeg = o.number("max_elevation_deg", m.maxElevationDeg);
  if (m.minElevationDeg <= -90 || m.maxElevationDeg >= 90)
    o.fail("max_elevation_deg", "elevations must lie strictly within -90..90 deg");
  if (m.minElevationDeg >= m.maxElevationDeg)
    o.fail("max_elevation_deg", "max_elevation_deg must be above min_elevation_deg");
  r.omniHeight = o.number("height", r.omniHeight, positive, "a height > 0 m");
}

/// Reads an optional sub-object of `parent` with `read(object)`, then rejects unknown keys.
template <class Read>
void section(Object& parent, const std::string& key, Read read) {
  parent.optional(key, [&](const Value& v) {
    Object o(v);
    read(o);
    o.finish();
  });
}

RobotConfig parseRobot(Object& o) {
  RobotConfig r;
  section(o, "start", [&](Object& s) {
    r.start.x = s.number("x", 0.0);
    r.start.z = s.number("z", 0.0);
    r.start.theta = geometry::wrapAngle(radians(s.number("heading_deg", 0.0)));
  });
  r.radius = o.number("radius", r.radius, positive, "a radius > 0 m");
  r.wheelBase = o.number("wheel_base", r.wheelBase, positive, "a wheel base > 0 m");
  r.maxWheelSpeed = o.number("max_wheel_speed", r.maxWheelSpeed, positive, "a speed > 0 m/s");
  r.maxWheelAccel =
      o.number("max_wheel_accel", r.maxWheelAccel, positive, "an acceleration > 0 m/s^2");
  section(o, "odometry_noise", [&](Object& n) {
    auto& on = r.odometryNoise;
    on.translationStdPerMetre = n.number("translation_per_m", 0.0, nonNegative, "a sigma >= 0");
    on.rotationStdPerRadian = n.number("rotation_per_rad", 0.0, nonNegative, "a sigma >= 0");
    on.rotationStdPerMetre = n.number("rotation_per_m", 0.0, nonNegative, "a sigma >= 0");
  });
  section(o, "pan_tilt", [&](Object& p) { parsePanTilt(p, r); });
  section(o, "perspective", [&](Object& p) { parsePerspective(p, r.perspective); });
  section(o, "omni", [&](Object& p) { parseOmni(p, r); });
  return r;
}

void checkFormat(Object& top) {
  const std::string format = top.required("format").string();
  if (format != "visnav-world")
    top.fail("format", "expected \"visnav-world\", got \"" + format + "\"");
  const int version = top.required("version").integer(1, 1 << 30);
  if (version > kFormatVersion)
    top.fail("version", "world format version " + std::to_string(version) +
                            " is newer than this VisNav reads (" + std::to_string(kFormatVersion) +
                            "); update VisNav or convert the file");
}

}  // namespace

World parseWorld(const std::string& jsonText, const std::filesystem::path& file) {
  const json_fields::Json doc = json_fields::parseDocument(jsonText, file);
  if (!doc.is_object())
    throw WorldError(
        file, "",
        std::string("expected a JSON object {...} at the top level, got ") + doc.type_name());
  Object top(Value(doc, "", file));
  checkFormat(top);  // before anything else: a newer file may well have fields we do not know

  World w;
  w.file = file;
  w.name = top.string("name", file.stem().string());
  const std::string textureDir = top.string("texture_dir", ".");
  w.textureDir = std::filesystem::absolute(file.parent_path() / textureDir).lexically_normal();
  if (w.textureDir.filename().empty()) w.textureDir = w.textureDir.parent_path();  // "dir/"
  const auto& dir = w.textureDir;
  w.floor = material(top, "floor", dir);
  w.ceiling = material(top, "ceiling", dir);
  w.ceilingHeight = top.number("ceiling_height", w.ceilingHeight, positive, "a height > 0 m");
  w.ambient = top.colour("ambient", w.ambient);
  w.walls = list<Wall>(top, "walls", [&](Object& o) { return parseWall(o, dir); });
  w.doors = list<Door>(top, "doors", [&](Object& o) { return parseDoor(o, dir); });
  w.posters = list<Poster>(top, "posters", [&](Object& o) { return parsePoster(o, dir); });
  w.boxes = list<Box>(top, "boxes", [&](Object& o) { return parseBox(o, dir); });
  w.cylinders = list<Cylinder>(top, "cylinders", [&](Object& o) { return parseCylinder(o, dir); });
  w.spheres = list<Sphere>(top, "spheres", [&](Object& o) { return parseSphere(o, dir); });
  w.panoramas = list<Panorama>(top, "panoramas", [&](Object& o) { return parsePanorama(o, dir); });
  w.docks = list<DockingStation>(top, "docks", [&](Object& o) { return parseDock(o, dir); });
  w.lights = list<Light>(top, "lights", parseLight);
  if (w.lights.size() > kMaxLights)
    top.fail("lights", "at most " + std::to_string(kMaxLights) + " lights (renderer limit), got " +
                           std::to_string(w.lights.size()));
  section(top, "robot", [&](Object& o) { w.robot = parseRobot(o); });
  top.finish();
  return w;
}

World loadWorld(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw WorldError(file, "", "no such world file");
  if (const auto bytes = std::filesystem::file_size(file, ec); !ec && bytes > kMaxFileBytes)
    throw WorldError(file, "",
                     "file too large (" + std::to_string(bytes) + " bytes, limit 16 MiB)");
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) throw WorldError(file, "", "cannot read the file");
  return parseWorld(text.str(), file);
}

}  // namespace visnav::sim
