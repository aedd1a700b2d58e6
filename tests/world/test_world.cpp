// The world file format (docs/world-format.md): the default world's layout promises and the
// loader's refusal of malformed files with messages that name the file and the field.

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "visnav/sim/world_loader.h"
#include "visnav_build_paths.h"

using namespace visnav::sim;
using Eigen::Vector2d;

namespace {

const std::string kDefaultWorld = visnav::build_paths::sourcePath("/resources/worlds/default.json");

double pointSegment(const Vector2d& p, const Vector2d& a, const Vector2d& b) {
  const Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double cross(const Vector2d& u, const Vector2d& v) {
  return u.x() * v.y() - u.y() * v.x();
}

/// Distance between segments ab and cd (0 when they cross).
double segmentSegment(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0))) return 0.0;
  return std::min(
      {pointSegment(a, c, d), pointSegment(b, c, d), pointSegment(c, a, b), pointSegment(d, a, b)});
}

/// The robot's centre line x = 0 for z in [0, 35].
const Vector2d kLineA{0.0, 0.0}, kLineB{0.0, 35.0};

double toCentreLine(const Vector2d& a, const Vector2d& b) {
  return segmentSegment(a, b, kLineA, kLineB);
}

QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& text) {
  const QString path = dir.filePath(name);
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly)) qFatal("cannot write %s", qPrintable(path));
  f.write(text);
  return path;
}

QByteArray header() {
  return R"("format": "visnav-world", "version": 1)";
}

}  // namespace

class TestWorld : public QObject {
  Q_OBJECT
 private slots:
  void defaultWorldLoads();
  void defaultWorldKeepsCentreLineFree();
  void malformedWorldIsRefused_data();
  void malformedWorldIsRefused();
  void missingFileIsRefused();
  void minimalWorldHasDocumentedDefaults();
  void unitsAreConverted();
};

void TestWorld::defaultWorldLoads() {
  const World w = loadWorld(kDefaultWorld);
  QCOMPARE(w.name, std::string("default office"));
  QVERIFY(w.doors.size() >= 10);
  const auto open = std::count_if(w.doors.begin(), w.doors.end(), [](auto& d) { return d.open; });
  QVERIFY(open > 0);
  QVERIFY(open < static_cast<long>(w.doors.size()));

  std::map<std::string, int> doorTextures;
  for (const Door& d : w.doors)
    if (!d.material.texture.empty()) ++doorTextures[d.material.texture];
  QVERIFY(std::any_of(doorTextures.begin(), doorTextures.end(),
                      [](auto& kv) { return kv.second >= 2; }));

  QVERIFY(std::any_of(w.posters.begin(), w.posters.end(), [](const Poster& p) {
    return p.bottom >= 1.7 && !p.material.texture.empty();
  }));
  QVERIFY(std::any_of(w.walls.begin(), w.walls.end(), [](const Wall& wall) {
    return wall.material.texture.empty() && (wall.b - wall.a).norm() >= 3.0;
  }));
  QVERIFY(std::any_of(w.cylinders.begin(), w.cylinders.end(), [](const Cylinder& c) {
    return std::abs(c.centre.x()) < 1.2 && c.centre.y() > 0 && c.centre.y() < 40;
  }));
  QVERIFY(std::any_of(w.docks.begin(), w.docks.end(),
                      [](const DockingStation& d) { return d.markers.size() == 4; }));
  QVERIFY(!w.lights.empty() && w.lights.size() <= 8);
  QVERIFY(!w.floor.texture.empty());
  QVERIFY(std::filesystem::is_regular_file(w.textureDir / w.floor.texture));

  const RobotConfig& r = w.robot;
  QCOMPARE(r.start.x, 0.0);
  QCOMPARE(r.start.z, 0.0);
  QCOMPARE(r.start.theta, 0.0);
  QCOMPARE(r.perspective.width, 640);
  QCOMPARE(r.omni.h, 197.0);
  QVERIFY(std::abs(r.maxPan - 165.0 * std::numbers::pi / 180) < 1e-12);
  QVERIFY(std::abs(r.minTilt + 30.0 * std::numbers::pi / 180) < 1e-12);
}

void TestWorld::defaultWorldKeepsCentreLineFree() {
  const World w = loadWorld(kDefaultWorld);
  constexpr double kMin = 0.55 - 1e-9;  // robot radius 0.25 + 0.3 m clearance
  for (std::size_t i = 0; i < w.walls.size(); ++i) {
    const Wall& s = w.walls[i];
    QVERIFY2(toCentreLine(s.a, s.b) - 0.5 * s.thickness >= kMin, qPrintable(QString::number(i)));
  }
  for (const Door& d : w.doors)
    if (!d.open) QVERIFY2(toCentreLine(d.a, d.b) - 0.03 >= kMin, d.name.c_str());
  for (const Cylinder& c : w.cylinders)
    QVERIFY2(pointSegment(c.centre, kLineA, kLineB) - c.radius >= kMin, c.name.c_str());
  for (const Box& b : w.boxes) {
    const Vector2d ex(std::cos(b.yaw), -std::sin(b.yaw)), ez(std::sin(b.yaw), std::cos(b.yaw));
    const Vector2d hx = 0.5 * b.size.x() * ex, hz = 0.5 * b.size.y() * ez;
    const Vector2d corners[4] = {b.centre + hx + hz, b.centre - hx + hz, b.centre - hx - hz,
                                 b.centre + hx - hz};
    for (int k = 0; k < 4; ++k)
      QVERIFY2(toCentreLine(corners[k], corners[(k + 1) % 4]) >= kMin, b.name.c_str());
  }
}

void TestWorld::malformedWorldIsRefused_data() {
  QTest::addColumn<QByteArray>("text");
  QTest::addColumn<QString>("field");
  QTest::addColumn<QString>("mentions");  // another part the message must contain

  const QByteArray h = header();
  QTest::newRow("syntax error") << "{" + h + ",, }"
                                << ""
                                << "line 1";
  QTest::newRow("empty file") << QByteArray("  \n") << ""
                              << "empty";
  QTest::newRow("not an object") << QByteArray("[1, 2]") << ""
                                 << "object";
  QTest::newRow("unknown top-level key") << "{" + h + R"(, "wals": []})"
                                         << "wals"
                                         << "unknown";
  QTest::newRow("unknown nested key") << "{" + h + R"(, "robot": {"pan_tilt": {"max_pan_dg": 10}}})"
                                      << "robot.pan_tilt.max_pan_dg"
                                      << "max_pan_deg";
  QTest::newRow("duplicate key") << "{" + h + R"(, "doors": [{"a": [0, 0], "a": [1, 0]}]})"
                                 << "doors[0].a"
                                 << "duplicate";
  QTest::newRow("wrong type") << "{" + h + R"(, "walls": [{"a": "0, 0", "b": [1, 0]}]})"
                              << "walls[0].a"
                              << "two numbers";
  QTest::newRow("missing required field") << "{" + h + R"(, "doors": [{"a": [0, 0]}]})"
                                          << "doors[0].b"
                                          << "missing";
  QTest::newRow("NaN as a string") << "{" + h + R"(, "ceiling_height": "NaN"})"
                                   << "ceiling_height"
                                   << "number";
  QTest::newRow("huge number") << "{" + h + R"(, "robot": {"radius": 1e999}})"
                               << "robot.radius"
                               << "finite";
  QTest::newRow("negative thickness")
      << "{" + h + R"(, "walls": [{"a": [0, 0], "b": [1, 0], "thickness": -0.1}]})"
      << "walls[0].thickness"
      << "thickness";
  QByteArray lights;
  for (int i = 0; i < 9; ++i) lights += QByteArray(i ? ", " : "") + R"({"position": [0, 2, 0]})";
  QTest::newRow("nine lights") << "{" + h + R"(, "lights": [)" + lights + "]}"
                               << "lights"
                               << "at most 8";
  QTest::newRow("missing texture")
      << "{" + h +
             R"(, "walls": [{"a": [0, 0], "b": [1, 0], "material": {"texture": "nope.jpg"}}]})"
      << "walls[0].material.texture"
      << "nope.jpg";
  QTest::newRow("material of the wrong type")
      << "{" + h + R"(, "walls": [{"a": [0, 0], "b": [1, 0], "material": 7}]})"
      << "walls[0].material"
      << "texture file name";
  QTest::newRow("texture outside the texture dir") << "{" + h + R"(, "floor": "../secret.jpg"})"
                                                   << "floor"
                                                   << "inside the texture directory";
  QTest::newRow("newer version") << QByteArray(R"({"format": "visnav-world", "version": 2})")
                                 << "version"
                                 << "newer";
  QTest::newRow("missing version") << QByteArray(R"({"format": "visnav-world"})") << "version"
                                   << "missing";
  QTest::newRow("wrong format") << QByteArray(R"({"format": "gazebo", "version": 1})") << "format"
                                << "visnav-world";
  QTest::newRow("door too narrow") << "{" + h + R"(, "doors": [{"a": [0, 0], "b": [0.2, 0]}]})"
                                   << "doors[0].b"
                                   << "0.3";
  QTest::newRow("poster upside down")
      << "{" + h + R"(, "posters": [{"a": [0, 0], "b": [1, 0], "bottom": 1.5, "top": 1.2}]})"
      << "posters[0].top"
      << "above";
  QTest::newRow("colour out of range") << "{" + h + R"(, "ambient": [1.5, 0, 0]})"
                                       << "ambient[0]"
                                       << "0..1";
  QTest::newRow("image too large") << "{" + h + R"(, "robot": {"perspective": {"width": 8000}}})"
                                   << "robot.perspective.width"
                                   << "16..4096";
  QTest::newRow("omni elevations swapped")
      << "{" + h + R"(, "robot": {"omni": {"min_elevation_deg": 20, "max_elevation_deg": 10}}})"
      << "robot.omni.max_elevation_deg"
      << "above";
  QTest::newRow("sphere without centre") << "{" + h + R"(, "spheres": [{"radius": 0.3}]})"
                                         << "spheres[0].centre"
                                         << "missing";
  QTest::newRow("sphere of radius 0")
      << "{" + h + R"(, "spheres": [{"centre": [0, 1.3, 0], "radius": 0}]})"
      << "spheres[0].radius"
      << "> 0";
  QTest::newRow("panorama without centre") << "{" + h + R"(, "panoramas": [{"radius": 0.5}]})"
                                           << "panoramas[0].centre"
                                           << "missing";
  QTest::newRow("panorama upside down")
      << "{" + h + R"(, "panoramas": [{"centre": [0, 0], "bottom": 1.6, "top": 0.6}]})"
      << "panoramas[0].top"
      << "above";
  QTest::newRow("panorama arc reversed")
      << "{" + h + R"(, "panoramas": [{"centre": [0, 0], "from_deg": 90, "to_deg": -90}]})"
      << "panoramas[0].to_deg"
      << "above from_deg";
  QTest::newRow("dock marker off the face")
      << "{" + h + R"(, "docks": [{"centre": [0, 0], "markers": [[0.5, 0]]}]})"
      << "docks[0].markers[0]"
      << "fit";
}

void TestWorld::malformedWorldIsRefused() {
  QFETCH(QByteArray, text);
  QFETCH(QString, field);
  QFETCH(QString, mentions);
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  const QString path = writeFile(dir, "broken_world.json", text);
  try {
    loadWorld(path.toStdString());
    QFAIL("loadWorld accepted a malformed world");
  } catch (const WorldError& e) {
    const QString what = QString::fromStdString(e.what());
    QVERIFY2(what.contains("broken_world.json"), qPrintable(what));
    QVERIFY2(what.contains(field), qPrintable(what));
    QVERIFY2(what.contains(mentions), qPrintable(what));
    QCOMPARE(QString::fromStdString(e.field()), field);
  }
}

void TestWorld::missingFileIsRefused() {
  QTemporaryDir dir;
  QVERIFY_THROWS_EXCEPTION(WorldError, loadWorld(dir.filePath("absent.json").toStdString()));
}

void TestWorld::minimalWorldHasDocumentedDefaults() {
  const World w = parseWorld("{" + header().toStdString() + "}", "mini.json");
  const World reference;
  QCOMPARE(w.name, std::string("mini"));
  QCOMPARE(w.ceilingHeight, reference.ceilingHeight);
  QCOMPARE(w.ambient, reference.ambient);
  QVERIFY(w.walls.empty() && w.doors.empty() && w.lights.empty() && w.docks.empty());
  QVERIFY(w.floor.texture.empty());
  QVERIFY(w.textureDir.is_absolute());
  const RobotConfig& r = w.robot;
  const RobotConfig d;
  QCOMPARE(r.radius, d.radius);
  QCOMPARE(r.wheelBase, d.wheelBase);
  QCOMPARE(r.maxWheelSpeed, d.maxWheelSpeed);
  QCOMPARE(r.maxWheelAccel, d.maxWheelAccel);
  QCOMPARE(r.odometryNoise.translationStdPerMetre, 0.0);
  QCOMPARE(r.minPan, d.minPan);
  QCOMPARE(r.maxTilt, d.maxTilt);
  QCOMPARE(r.maxPanRate, d.maxPanRate);
  QCOMPARE(r.panTiltHeight, d.panTiltHeight);
  QCOMPARE(r.perspective.width, 640);
  QCOMPARE(r.perspective.fx, 525.0);
  QCOMPARE(r.perspective.hasDistortion(), false);
  QCOMPARE(r.omni.size, 640);
  QCOMPARE(r.omni.minElevationDeg, -35.0);
  QCOMPARE(r.omniHeight, d.omniHeight);

  const World one = parseWorld("{" + header().toStdString() + R"(,
      "walls": [{"a": [0, 0], "b": [2, 0]}], "doors": [{"a": [0, 1], "b": [0, 2]}]})",
                               "one.json");
  QCOMPARE(one.walls.at(0).height, Wall{}.height);
  QCOMPARE(one.walls.at(0).thickness, Wall{}.thickness);
  QCOMPARE(one.walls.at(0).material.colour, Material{}.colour);
  QCOMPARE(one.doors.at(0).height, Door{}.height);
  QCOMPARE(one.doors.at(0).open, false);

  // A sphere (the globe of global servoing): centre in 3D, the default radius.
  const World globe = parseWorld("{" + header().toStdString() + R"(,
      "spheres": [{"name": "globe", "centre": [0.5, 1.3, -2]}]})",
                                 "globe.json");
  QCOMPARE(int(globe.spheres.size()), 1);
  QCOMPARE(globe.spheres.at(0).name, std::string("globe"));
  QCOMPARE(globe.spheres.at(0).centre, Eigen::Vector3d(0.5, 1.3, -2));
  QCOMPARE(globe.spheres.at(0).radius, Sphere{}.radius);

  // A panorama (the semi-cylinder of global servoing): an arc in degrees, the defaults.
  const World wall = parseWorld("{" + header().toStdString() + R"(,
      "panoramas": [{"centre": [1, 2], "radius": 0.5, "bottom": 0.65, "top": 1.6,
                     "from_deg": -90, "to_deg": 90}, {"centre": [0, 0]}]})",
                                "panorama.json");
  QCOMPARE(int(wall.panoramas.size()), 2);
  QCOMPARE(wall.panoramas.at(0).centre, Eigen::Vector2d(1, 2));
  QCOMPARE(wall.panoramas.at(0).top, 1.6);
  QCOMPARE(wall.panoramas.at(0).fromDeg, -90.0);
  QCOMPARE(wall.panoramas.at(1).radius, Panorama{}.radius);
  QCOMPARE(wall.panoramas.at(1).toDeg, Panorama{}.toDeg);

  // A product box: one texture, a cell of it a face.
  const World product = parseWorld("{" + header().toStdString() + R"(,
      "boxes": [{"centre": [0, 0], "size": [0.06, 0.16], "height": 0.045, "face_atlas": true},
                {"centre": [1, 0], "size": [1, 1]}]})",
                                   "product.json");
  QVERIFY(product.boxes.at(0).faceAtlas);
  QVERIFY(!product.boxes.at(1).faceAtlas);
}

void TestWorld::unitsAreConverted() {
  const World w = parseWorld("{" + header().toStdString() + R"(,
      // comments are allowed
      "boxes": [{"centre": [1, 2], "size": [1, 1], "yaw_deg": 90}],
      "robot": {"start": {"x": 1, "z": 2, "heading_deg": 270},
                "pan_tilt": {"max_pan_deg": 90, "max_tilt_rate_deg": 45}}})",
                             "units.json");
  QVERIFY(std::abs(w.boxes.at(0).yaw - std::numbers::pi / 2) < 1e-12);
  QVERIFY(std::abs(w.robot.start.theta + std::numbers::pi / 2) < 1e-12);  // wrapped
  QVERIFY(std::abs(w.robot.maxPan - std::numbers::pi / 2) < 1e-12);
  QVERIFY(std::abs(w.robot.maxTiltRate - std::numbers::pi / 4) < 1e-12);
  QCOMPARE(w.robot.start.x, 1.0);
}

QTEST_APPLESS_MAIN(TestWorld)
#include "test_world.moc"
