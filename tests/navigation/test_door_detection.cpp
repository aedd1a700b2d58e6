// Door detection (sec. 3.2 a) on rendered images: a small labelled set from the default world
// and one generated layout (fixed seed) with false-positive and false-negative rates asserted
// (docs/navigation.md "Doors"), and scenes built in code as
// negative controls: a poster, a shelf, a pillar and a door painted flat on the wall are not
// doors; the same wall with a real door frame (also with a leaf coloured like the wall) is.

#include <QtTest>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "door_dataset.h"
#include "osg_render_service.h"
#include "visnav/navigation/door_detector.h"
#include "visnav/sim/world_loader.h"
#include "visnav_build_paths.h"

using namespace visnav;
using namespace visnav::bench;

namespace {

constexpr double kPi = std::numbers::pi;
// Bounds of the 100-image subset (renderedSetMeetsThresholds).
constexpr double kMaxFp = 0.06, kMaxFn = 0.06;

std::filesystem::path resources() {
  return std::filesystem::path(visnav::build_paths::sourceDir()) / "resources";
}

sim::Material plain(float r, float g, float b) {
  sim::Material m;
  m.colour = {r, g, b};
  return m;
}

const sim::Material kPaint = plain(0.85f, 0.84f, 0.8f);

/// A wall across z = 3 facing the origin, with a door in a gap at x in [-0.45, 0.45] when
/// `door` is set.
sim::World scene(bool door, const sim::Material& leaf, const sim::Material& frame) {
  sim::World w;
  w.name = "door control";
  w.textureDir = resources() / "textures";
  w.floor.texture = "floor_gravel.jpg";
  w.floor.textureTile_m = 1.0;
  w.ceiling = plain(0.92f, 0.92f, 0.9f);
  w.ambient = {0.3f, 0.3f, 0.3f};
  w.lights.push_back({"top", {0, 2.5, 1.5}, {1, 1, 1}, 0.6f});
  if (door) {
    w.walls.push_back({{-4, 3}, {-0.45, 3}, 2.6, 0.1, kPaint});
    w.walls.push_back({{0.45, 3}, {4, 3}, 2.6, 0.1, kPaint});
    sim::Door d;
    d.name = "door";
    d.a = {-0.45, 3};
    d.b = {0.45, 3};
    d.material = leaf;
    d.frame = frame;
    w.doors.push_back(d);
  } else {
    w.walls.push_back({{-4, 3}, {4, 3}, 2.6, 0.1, kPaint});
  }
  // Behind the wall: a closed box so the background is defined.
  w.walls.push_back({{-4, 3}, {-4, 7}, 2.6, 0.1, kPaint});
  w.walls.push_back({{4, 3}, {4, 7}, 2.6, 0.1, kPaint});
  w.walls.push_back({{-4, 7}, {4, 7}, 2.6, 0.1, kPaint});
  return w;
}

/// A poster on the z = 3 wall facing the origin, centred at x.
sim::Poster poster(double x, double width, double bottom, double top, sim::Material m) {
  sim::Poster p;
  p.a = {x + 0.5 * width, 2.945};  // a -> b along -x: the normal faces -z
  p.b = {x - 0.5 * width, 2.945};
  p.bottom = bottom;
  p.top = top;
  p.material = std::move(m);
  return p;
}

struct Seen {
  std::vector<navigation::DoorDetection> panTilt, omni;
};

/// Renders the scene from `pose` with both cameras (pan-tilt straight ahead) and detects doors
/// with the detectors' defaults.
Seen look(const sim::World& w, const geometry::RobotPose& pose) {
  auto r = simosg::createOsgRenderService(w);
  Eigen::Isometry3d wMo = geometry::toIsometry(pose);
  wMo.translate(Eigen::Vector3d(0, w.robot.omniHeight, 0));
  Eigen::Isometry3d wMc = geometry::toIsometry(pose);
  wMc.translate(Eigen::Vector3d(0, w.robot.panTiltHeight, w.robot.panTiltForward));
  wMc.rotate(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()));
  Seen s;
  s.panTilt = navigation::detectDoors(r->renderPerspective(wMc, w.robot.perspective),
                                      {w.robot.perspective, w.robot.panTiltHeight, 0.0, 0.0});
  s.omni = navigation::OmniDoorDetector(w.robot.omni, w.robot.omniHeight)
               .detect(r->renderOmni(wMo, w.robot.omni));
  return s;
}
/// ... from the origin, heading +z.
Seen look(const sim::World& w) {
  return look(w, geometry::RobotPose{0, 0, 0});
}

bool seesTheDoor(const std::vector<navigation::DoorDetection>& d, double robotZ = 0.0) {
  for (const auto& x : d)
    qInfo("detected %s: posts at %.3f / %.3f rad, width %.2f m, range %.2f m", x.view.c_str(),
          x.bearingLeft, x.bearingRight, x.width, x.range);
  if (d.size() != 1) return false;
  // Posts at x = +-0.48 (centres), 3 m ahead: azimuths +-atan(0.48 / (3 - z)), left positive.
  const double expect = std::atan2(0.48, 3.0 - robotZ);
  return std::abs(d[0].bearingLeft - expect) < 0.04 && std::abs(d[0].bearingRight + expect) < 0.04;
}

}  // namespace

class TestDoorDetection : public QObject {
  Q_OBJECT
 private slots:
  void renderedSetMeetsThresholds() {
    std::vector<DoorLayout> layouts{defaultDoorLayout(resources() / "worlds" / "default.json"),
                                    generatedDoorLayout(resources() / "textures", 1, false)};
    DoorSetOptions o;
    o.posesPerLayout = 25;  // 100 images
    o.seed = 11;
    const auto r = runDoorSet(layouts, o);
    qInfo(
        "%d images, %d labelled doors, %d detections scored (%d excused): TP %d FP %d FN %d, "
        "fp rate %.3f, fn rate %.3f (omni fp %.3f fn %.3f; pan-tilt fp %.3f fn %.3f)",
        r.all.images, r.all.labelled, r.all.truePositives + r.all.falsePositives, r.all.ignored,
        r.all.truePositives, r.all.falsePositives, r.all.falseNegatives, r.all.fpRate(),
        r.all.fnRate(), r.omni.fpRate(), r.omni.fnRate(), r.panTilt.fpRate(), r.panTilt.fnRate());
    QCOMPARE(r.all.images, 100);
    QVERIFY(r.all.labelled >= 30);
    // The bench's targets are fp <= 0.03, fn <= 0.05 (issue 7) on 1 080 images; on these 100
    // images (one error moves a rate by 0.02-0.03) this guards the measured level
    // (docs/benchmarks.md) against regressions.
    QVERIFY(r.all.fpRate() <= kMaxFp);
    QVERIFY(r.all.fnRate() <= kMaxFn);
  }

  void renderedSetCatchesAWeakDetector() {
    // Negative control of the rates: the same kind of set (fewer poses) with the frame pattern
    // weakened — no lintel needed, posts may go on above it — must fail the fp bound above.
    std::vector<DoorLayout> layouts{generatedDoorLayout(resources() / "textures", 1, false)};
    DoorSetOptions o;
    o.posesPerLayout = 10;
    o.seed = 11;
    o.detector.minTopSupport = 0.0;
    o.detector.maxPostExtension = 1.0;
    const auto r = runDoorSet(layouts, o);
    qInfo("weak detector: TP %d FP %d FN %d, fp rate %.3f, fn rate %.3f", r.all.truePositives,
          r.all.falsePositives, r.all.falseNegatives, r.all.fpRate(), r.all.fnRate());
    QVERIFY(r.all.fpRate() > kMaxFp);
  }

  void matchingCountsErrors() {
    // The matcher itself: a detection off the labelled door is a false positive and the door a
    // false negative; the right one is a true positive.
    DoorImageLabels labels;
    DoorLabel l;
    l.bearingLeft = 0.3;
    l.bearingRight = 0.1;
    l.visible = l.inView = true;
    labels.doors.push_back(l);
    navigation::DoorDetection good, bad;
    good.bearingLeft = 0.31;
    good.bearingRight = 0.11;
    good.bearing = 0.21;
    bad.bearingLeft = -0.5;
    bad.bearingRight = -0.7;
    bad.bearing = -0.6;
    const auto m = matchDoors(labels, {good});
    QCOMPARE(m.truePositives, 1);
    QCOMPARE(m.falsePositives + m.falseNegatives, 0);
    const auto w = matchDoors(labels, {bad});
    QCOMPARE(w.falsePositives, 1);
    QCOMPARE(w.falseNegatives, 1);
  }

  void doorFrameIsDetected() {
    // Positive twins of the controls below: a wooden door, and a door whose leaf is painted
    // like the wall but whose frame stands out.
    sim::Material wood;
    wood.texture = "door_wood.jpg";
    const auto a = look(scene(true, wood, plain(0.3f, 0.3f, 0.32f)));
    QVERIFY2(seesTheDoor(a.panTilt), "pan-tilt: wooden door");
    QVERIFY2(seesTheDoor(a.omni, 0.0), "omni: wooden door");
    const auto b = look(scene(true, kPaint, plain(0.3f, 0.3f, 0.32f)));
    QVERIFY2(seesTheDoor(b.panTilt), "pan-tilt: wall-coloured leaf, dark frame");
    QVERIFY2(seesTheDoor(b.omni), "omni: wall-coloured leaf, dark frame");
  }

  void posterShelfPillarAreNoDoors() {
    auto w = scene(false, {}, {});
    sim::Material photo;
    photo.texture = "poster_rocket.jpg";
    w.posters.push_back(poster(-1.2, 0.9, 0.9, 1.9, photo));
    sim::Box shelf;
    shelf.name = "shelf";
    shelf.centre = {0.2, 2.75};
    shelf.size = {0.9, 0.35};
    shelf.height = 1.4;
    shelf.material.texture = "door_wood.jpg";
    w.boxes.push_back(shelf);
    sim::Cylinder pillar;
    pillar.centre = {1.3, 2.6};
    pillar.radius = 0.2;
    pillar.height = 2.6;
    pillar.material = plain(0.75f, 0.74f, 0.72f);
    w.cylinders.push_back(pillar);
    const auto s = look(w);
    QCOMPARE(int(s.panTilt.size()), 0);
    QCOMPARE(int(s.omni.size()), 0);
  }

  void postsMustEndAtTheLintel() {
    // Drawn level image (no renderer): a dark frame 0.96 m wide, lintel 2.06 m, 3 m ahead of a
    // camera 1.1 m high. Twin: the same frame whose posts go on above the lintel after a 14 px
    // break (a pillar's or shelf's edges with a horizontal edge between them): no door, and
    // detected again when the post-extension rule is switched off.
    geometry::CameraIntrinsics k;
    k.width = 640;
    k.height = 480;
    k.fx = k.fy = 525;
    k.cx = 319.5;
    k.cy = 239.5;
    const navigation::LevelCamera cam{k, 1.1, 0.0, 0.0};
    const auto row = [&](double h) { return int(std::lround(k.cy - k.fy * (h - 1.1) / 3.0)); };
    const auto col = [&](double x) { return int(std::lround(k.cx - k.fx * x / 3.0)); };
    const auto draw = [&](bool extended) {
      cv::Mat img(480, 640, CV_8UC1, cv::Scalar(200));
      img.rowRange(row(0.0), 480).setTo(90);
      const int top = row(2.06), foot = row(0.0);
      for (double x : {0.48, -0.48})
        cv::rectangle(img, cv::Point(col(x) - 5, top), cv::Point(col(x) + 5, foot), cv::Scalar(60),
                      cv::FILLED);
      cv::rectangle(img, cv::Point(col(0.48) - 5, top), cv::Point(col(-0.48) + 5, top + 10),
                    cv::Scalar(60), cv::FILLED);
      cv::rectangle(img, cv::Point(col(0.48) + 6, top + 11), cv::Point(col(-0.48) - 6, foot),
                    cv::Scalar(140), cv::FILLED);
      if (extended)
        for (double x : {0.48, -0.48})
          cv::rectangle(img, cv::Point(col(x) - 5, 20), cv::Point(col(x) + 5, top - 14),
                        cv::Scalar(60), cv::FILLED);
      return img;
    };
    const auto frame = navigation::detectDoors(draw(false), cam);
    QVERIFY2(seesTheDoor(frame), "drawn door frame");
    QCOMPARE(int(navigation::detectDoors(draw(true), cam).size()), 0);
    navigation::DoorDetectorOptions off;
    off.maxPostExtension = 1.0;
    QVERIFY2(!navigation::detectDoors(draw(true), cam, off).empty(), "rule switched off");
  }

  void doorAheadAtPassingRange() {
    // A door straight ahead at 1.5-2.0 m (door passing's facing case; sec. 3.2 c) must be found
    // by the omni detector with its defaults, both posts within 0.04 rad: doors 4 (open), 2
    // (closed, wood) and 8 (closed, painted) of the default world, seen from the corridor.
    // Negative control: 1.2 m from the door plane the lintel is above the mirror's upper rim
    // (25 deg; docs/navigation.md "Doors"): nothing may be reported there.
    const auto world = sim::loadWorld(resources() / "worlds" / "default.json");
    auto r = simosg::createOsgRenderService(world);
    const navigation::OmniDoorDetector detector(world.robot.omni, world.robot.omniHeight);
    const auto detect = [&](double doorZ, double dist) {
      const geometry::RobotPose pose{1.2 - dist, doorZ, 0.5 * kPi};  // facing +x, the left wall
      Eigen::Isometry3d wMo = geometry::toIsometry(pose);
      wMo.translate(Eigen::Vector3d(0, world.robot.omniHeight, 0));
      return detector.detect(r->renderOmni(wMo, world.robot.omni));
    };
    int seen = 0, cases = 0;
    for (const double doorZ : {16.0, 9.0, 30.0})
      for (const double dist : {1.5, 1.6, 1.75, 1.9, 2.0}) {
        // Posts' centres 0.48 m either side of the door centre, the frame's face 0.07 m in
        // front of the wall's centre line.
        const double expect = std::atan2(0.48, dist - 0.07);
        bool ok = false;
        for (const auto& d : detect(doorZ, dist))
          ok = ok || (std::abs(d.bearingLeft - expect) < 0.04 &&
                      std::abs(d.bearingRight + expect) < 0.04);
        qInfo("door at z %.0f, %.2f m ahead: %s", doorZ, dist, ok ? "found" : "MISSED");
        ++cases;
        seen += ok ? 1 : 0;
      }
    QCOMPARE(seen, cases);
    for (const double doorZ : {16.0, 9.0, 30.0}) {
      const auto near = detect(doorZ, 1.2);
      const bool ahead = std::any_of(near.begin(), near.end(),
                                     [](const auto& d) { return std::abs(d.bearing) < 0.6; });
      QVERIFY2(!ahead, "a door reported ahead with its lintel out of view");
    }
  }

  void doorPaintedFlatOnTheWallIsNoDoor() {
    // A door-sized rectangle in the wall's own colour, flat on the wall (a door painted like
    // the wall, frame included, without the frame's relief): its posts are invisible, so
    // nothing may be reported.
    auto w = scene(false, {}, {});
    w.posters.push_back(poster(0.0, 0.96, 0.0, 2.06, kPaint));
    const auto s = look(w);
    QCOMPARE(int(s.panTilt.size()), 0);
    QCOMPARE(int(s.omni.size()), 0);
  }
};

QTEST_GUILESS_MAIN(TestDoorDetection)
#include "test_door_detection.moc"
