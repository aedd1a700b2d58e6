// The door set's run (bench/door_dataset.h): random robot poses per layout, the omni and
// pan-tilt images rendered, detected, labelled and matched.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>

#include "door_cameras.h"
#include "door_dataset.h"
#include "door_dump.h"
#include "osg_render_service.h"

namespace visnav::bench {

namespace {

using door::kDeg;
using door::v2;

}  // namespace

DoorSetResult runDoorSet(const std::vector<DoorLayout>& layouts, const DoorSetOptions& o) {
  DoorSetResult r;
  double msOmni = 0, msPt = 0;
  int nOmni = 0, nPt = 0;
  for (const auto& layout : layouts) {
    auto renderer = simosg::createOsgRenderService(layout.world);
    const auto& robot = layout.world.robot;
    navigation::OmniDoorDetector::Options oo;
    oo.detector = o.detector;
    oo.maxRange = o.omniMaxRange;
    const navigation::OmniDoorDetector omni(robot.omni, robot.omniHeight, oo);
    std::mt19937_64 rng(o.seed * 1000003 + std::hash<std::string>{}(layout.name) % 1000);
    std::uniform_real_distribution<double> ux(layout.xMin, layout.xMax),
        uz(layout.zMin, layout.zMax), uh(-std::numbers::pi, std::numbers::pi),
        upan(robot.minPan, robot.maxPan), utilt(-3 * kDeg, 3 * kDeg);
    DoorMatchCounts layoutCounts;
    int done = 0;
    while (done < o.posesPerLayout) {
      geometry::RobotPose pose{ux(rng), uz(rng), uh(rng)};
      if (!layout.rooms.empty() && std::bernoulli_distribution(1.0 / 3.0)(rng)) {
        const auto& room =
            layout
                .rooms[std::uniform_int_distribution<std::size_t>(0, layout.rooms.size() - 1)(rng)];
        pose.x = std::uniform_real_distribution<double>(room.xMin, room.xMax)(rng);
        pose.z = std::uniform_real_distribution<double>(room.zMin, room.zMax)(rng);
      }
      double pan = upan(rng);
      const double tilt = utilt(rng);
      // Most of the time the pan-tilt looks at a door nearby, as door passing would.
      std::vector<Eigen::Vector2d> near;
      for (const auto& d : layout.world.doors)
        if ((0.5 * (d.a + d.b) - v2(pose.x, pose.z)).norm() < 7.0)
          near.push_back(0.5 * (d.a + d.b));
      if (!near.empty() && std::bernoulli_distribution(0.6)(rng)) {
        const auto& m = near[std::uniform_int_distribution<std::size_t>(0, near.size() - 1)(rng)];
        pan = std::clamp(door::azimuthFrom(pose, Eigen::Vector3d(pose.x, 0, pose.z), m) +
                             std::uniform_real_distribution<double>(-12 * kDeg, 12 * kDeg)(rng),
                         robot.minPan, robot.maxPan);
      }
      // Keep the cameras out of furniture and pillars.
      bool clear = true;
      for (const auto& b : layout.world.boxes)
        if ((b.centre - v2(pose.x, pose.z)).norm() < 0.5 * b.size.maxCoeff() + 0.4) clear = false;
      for (const auto& cy : layout.world.cylinders)
        if ((cy.centre - v2(pose.x, pose.z)).norm() < cy.radius + 0.4) clear = false;
      if (!clear) continue;
      ++done;
      for (DoorCamera cam : {DoorCamera::Omni, DoorCamera::PanTilt}) {
        cv::Mat image;
        std::vector<navigation::DoorDetection> det;
        if (cam == DoorCamera::Omni) {
          image = renderer->renderOmni(door::omniPose(layout.world, pose), robot.omni);
          const auto t0 = std::chrono::steady_clock::now();
          det = omni.detect(image);
          msOmni += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                        .count();
          ++nOmni;
        } else {
          image = renderer->renderPerspective(door::panTiltPose(layout.world, pose, pan, tilt),
                                              robot.perspective);
          const auto t0 = std::chrono::steady_clock::now();
          det = navigation::detectDoors(image, {robot.perspective, robot.panTiltHeight, tilt, pan},
                                        o.detector);
          msPt += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                      .count();
          ++nPt;
        }
        const auto labels = labelDoors(layout, cam, pose, pan, tilt);
        const auto m = matchDoors(labels, det);
        for (auto f : classifyDoorFailures(layout, cam, pose, labels, det)) {
          f.pose = done;
          r.failures.push_back(std::move(f));
        }
        (cam == DoorCamera::Omni ? r.omni : r.panTilt).add(m);
        layoutCounts.add(m);
        if (!o.dumpDir.empty() && (m.falsePositives || m.falseNegatives))
          dumpDoorImage(o.dumpDir,
                        layout.name + "_" + std::to_string(done) + "_" + doorCameraName(cam), cam,
                        image, robot.omni, omni.options(), labels, det);
      }
    }
    r.perLayout.emplace_back(layout.name, layoutCounts);
    (layout.heldOut ? r.heldOut : r.tuning).add(layoutCounts);
    r.all.add(layoutCounts);
  }
  r.detectMsOmni = nOmni ? msOmni / nOmni : 0;
  r.detectMsPanTilt = nPt ? msPt / nPt : 0;
  return r;
}

}  // namespace visnav::bench
