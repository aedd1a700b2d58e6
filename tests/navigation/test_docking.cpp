// Docking with visual homing controller (a) (thesis sec. 4.4.1, table 4.1) on the docking
// station's four markers of resources/worlds/default.json:
//  - controller on ideal (projected) markers: 9 starts 1 m behind the docking pose, +-0.2 m
//    lateral, +-10 deg heading, converge from image errors alone; negative controls: eq. 4.14
//    read literally and no lateral fusion do not dock, mis-ordered markers are refused;
//  - the former stalls of bench docking_final (seed 1): all 20 bench starts dock; the old
//    controller (gained rotation prediction, no bearing fade) stalls on start 4 (kinematic) and
//    on start 16 (rendered, seed 1016); controller (a) behind the HomingControl interface;
//  - the marker detector on rendered pan-tilt images against the markers projected from the
//    world (pixel error), and a mirrored template it must refuse;
//  - closed loop in the simulator (sim-osg plugin, lock-step, BehaviourTask at 10 Hz), errors
//    against the SimulatorOracle, no collision.

#include <QtTest>
#include <opencv2/core.hpp>
#include <random>

#include "docking_kinematics.h"
#include "navigation_bench_docking_final.h"
#include "osg_render_service.h"
#include "visnav/navigation/docking_behaviour.h"
#include "visnav/navigation/homing_jacobian_controller.h"
#include "visnav/sim/world_loader.h"
#include "visnav_build_paths.h"

using namespace visnav;
using namespace std::chrono_literals;

namespace {

const std::filesystem::path kWorld = std::filesystem::path(visnav::build_paths::sourceDir()) /
                                     "resources" / "worlds" / "default.json";
constexpr double kStandoff = 0.95;  // docking pose: axle 0.95 m in front of the face

navigation::DockingTemplate worldTemplate(const sim::World& w) {
  const auto& d = w.docks.at(0);
  std::vector<navigation::PlanePoint> m;
  for (const auto& p : d.markers) m.push_back({p.x(), p.y()});
  return navigation::DockingTemplate::fromMarkers(m, d.markerRadius);
}

docking_rig::Station station(const sim::World& w) {
  const auto& d = w.docks.at(0);
  docking_rig::Station s;
  s.centre = d.centre;
  s.yaw = d.yaw;
  s.depth = d.size.y();
  s.height = d.height;
  const auto t = worldTemplate(w);
  for (int i = 0; i < 4; ++i)
    s.markers[std::size_t(i)] = {t.markers[std::size_t(i)].x, t.markers[std::size_t(i)].y};
  s.markerRadius = d.markerRadius;
  return s;
}

Eigen::Isometry3d cameraPose(const sim::World& w, const geometry::RobotPose& r, double pan,
                             double tilt) {
  Eigen::Isometry3d rMp = Eigen::Isometry3d::Identity();
  rMp.translate(Eigen::Vector3d(0.0, w.robot.panTiltHeight, w.robot.panTiltForward));
  rMp.rotate(Eigen::AngleAxisd(pan, Eigen::Vector3d::UnitY()));
  rMp.rotate(Eigen::AngleAxisd(-tilt, Eigen::Vector3d::UnitX()));
  const Eigen::Isometry3d pMc(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()));
  return geometry::toIsometry(r) * rMp * pMc;
}

/// Pan/tilt that look at the template's centre from robot pose r.
std::pair<double, double> lookAtDock(const sim::World& w, const docking_rig::Station& s,
                                     const geometry::RobotPose& r) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4; ++i) c += 0.25 * s.marker(i);
  const Eigen::Vector3d p = geometry::toIsometry(r).inverse() * c -
                            Eigen::Vector3d(0, w.robot.panTiltHeight, w.robot.panTiltForward);
  const double pan = std::atan2(p.x(), p.z());
  const double tilt = std::max(w.robot.minTilt, std::atan2(p.y(), std::hypot(p.x(), p.z())));
  return {pan, tilt};
}

struct Start {
  double lateral, headingDeg;
};

}  // namespace

class TestDocking : public QObject {
  Q_OBJECT
  sim::World world_;
  QTemporaryDir tmp_;

 private slots:
  void initTestCase() {
    world_ = sim::loadWorld(kWorld);
    QVERIFY(!world_.docks.empty());
    cv::setNumThreads(2);
  }

  // --- controller on ideal markers -------------------------------------------------------
  void controllerDocksFromNineStarts() {
    const auto s = station(world_);
    const auto goal = s.dockingPose(kStandoff);
    double maxLat = 0, maxHd = 0;
    for (double lat : {-0.2, 0.0, 0.2})
      for (double hd : {-10.0, 0.0, 10.0}) {
        navigation::JacobianHomingController c(s.tmpl());
        const auto r = docking_rig::run(
            c, s, goal, {goal.x - 1.0, goal.z + lat, goal.theta + hd * M_PI / 180}, 40.0);
        qInfo(
            "start lat %+.2f hd %+.0f: converged %d after %.1f s, lateral %.4f m, "
            "heading %.2f deg, longitudinal %.4f m",
            lat, hd, r.converged, r.time, r.lateral, r.headingDeg, r.longitudinal);
        QVERIFY(r.converged);
        maxLat = std::max(maxLat, std::abs(r.lateral));
        maxHd = std::max(maxHd, std::abs(r.headingDeg));
      }
    QVERIFY2(maxLat <= 0.01, qPrintable(QString::number(maxLat)));
    QVERIFY2(maxHd <= 1.0, qPrintable(QString::number(maxHd)));
  }

  void literalFusionAndNoFusionDoNotDock() {
    // Negative controls: eq. 4.14 read literally (its turn term vanishes at the goal) and no
    // fusion of the lateral command (the robot only aligns its heading).
    const auto s = station(world_);
    const auto goal = s.dockingPose(kStandoff);
    for (const auto fusion : {navigation::DockingFusion::Thesis, navigation::DockingFusion::None}) {
      int docked = 0;
      for (double lat : {-0.2, 0.2})
        for (double hd : {-10.0, 10.0}) {
          navigation::JacobianHomingSettings set;
          set.fusion = fusion;
          navigation::JacobianHomingController c(s.tmpl(), set);
          const auto r = docking_rig::run(
              c, s, goal, {goal.x - 1.0, goal.z + lat, goal.theta + hd * M_PI / 180}, 40.0);
          qInfo("fusion %d lat %+.2f hd %+.0f: converged %d lateral %.3f heading %.1f", int(fusion),
                lat, hd, r.converged, r.lateral, r.headingDeg);
          if (r.converged && std::abs(r.lateral) <= 0.02 && std::abs(r.headingDeg) <= 2) ++docked;
        }
      QVERIFY2(docked <= 1, qPrintable(QString::number(docked)));
    }
  }

  void fixedGainDocksToo() {
    // Eq. 4.9 no longer decides convergence. Before eq. 4.11's prediction used the full
    // heading estimate this was the negative control for eq. 4.9 (with k = 1 at most 6 of 9
    // settled); now the gain only shapes the turn rate and k = 1 docks all 9 starts as well.
    const auto s = station(world_);
    const auto goal = s.dockingPose(kStandoff);
    navigation::JacobianHomingSettings set;
    set.adaptiveGain = false;
    int docked = 0;
    for (double lat : {-0.2, 0.0, 0.2})
      for (double hd : {-10.0, 0.0, 10.0}) {
        navigation::JacobianHomingController c(s.tmpl(), set);
        const auto r = docking_rig::run(
            c, s, goal, {goal.x - 1.0, goal.z + lat, goal.theta + hd * M_PI / 180}, 40.0);
        qInfo("fixed gain lat %+.2f hd %+.0f: converged %d, lateral %.4f m, heading %.2f deg", lat,
              hd, r.converged, r.lateral, r.headingDeg);
        docked += r.converged && std::abs(r.lateral) <= 0.01 && std::abs(r.headingDeg) <= 1.0;
      }
    QCOMPARE(docked, 9);
  }

  void misorderedMarkersAreRefused() {
    const auto s = station(world_);
    const auto goal = s.dockingPose(kStandoff);
    navigation::JacobianHomingController c(s.tmpl());
    std::array<navigation::PlanePoint, 4> ref{}, cur{};
    QVERIFY(docking_rig::project(s, goal, ref));
    c.setReference(ref);
    QVERIFY(docking_rig::project(s, {goal.x - 0.5, goal.z + 0.1, goal.theta}, cur));
    QVERIFY(c.step(cur).valid);
    for (const auto& [a, b] : {std::pair{0, 1}, std::pair{0, 2}, std::pair{1, 3}}) {
      auto bad = cur;
      std::swap(bad[std::size_t(a)], bad[std::size_t(b)]);
      const auto st = c.step(bad);
      qInfo("swap %d-%d: %s", a, b, st.reason.c_str());
      QVERIFY(!st.valid);
      QCOMPARE(st.twist.v, 0.0);
      QCOMPARE(st.twist.omega, 0.0);
    }
    auto bad = ref;
    std::swap(bad[0], bad[3]);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, c.setReference(bad));
  }

  // --- the former stalls of bench docking_final (seed 1) ----------------------------------
  void formerStallStartConverges() {
    // The bench's 20 starts (same generator and seed as bench::runDockingFinal). Before the fix
    // start 4 (+2.8 cm, +2.7 deg) stalled at the goal depth with 2.4 deg heading: the gained
    // w_phi of eq. 4.9 left part of the heading in the residual of eq. 4.12, read as lateral
    // motion that cancelled the true lateral error, and the bearing term held the robot turned.
    const auto s = station(world_);
    const auto goal = s.dockingPose(kStandoff);
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> lat(-0.2, 0.2), hd(-10.0, 10.0);
    std::vector<Start> starts;
    for (int i = 0; i < 20; ++i) {
      const double l = lat(rng);
      starts.push_back({l, hd(rng)});
    }
    QVERIFY(std::abs(starts[4].lateral - 0.0279) < 1e-4 &&
            std::abs(starts[4].headingDeg - 2.70) < 0.01);
    const auto runAll = [&](const navigation::JacobianHomingSettings& set, double& maxLat,
                            double& maxHd, int only = -1) {
      int ok = 0;
      maxLat = maxHd = 0;
      for (int i = 0; i < 20; ++i) {
        if (only >= 0 && i != only) continue;
        navigation::JacobianHomingController c(s.tmpl(), set);
        const auto r =
            docking_rig::run(c, s, goal,
                             {goal.x - 1.0, goal.z + starts[std::size_t(i)].lateral,
                              goal.theta + starts[std::size_t(i)].headingDeg * M_PI / 180},
                             40.0);
        ok += r.converged && std::abs(r.lateral) <= 0.02 && std::abs(r.headingDeg) <= 2.0;
        maxLat = std::max(maxLat, std::abs(r.lateral));
        maxHd = std::max(maxHd, std::abs(r.headingDeg));
      }
      return ok;
    };
    double maxLat = 0, maxHd = 0;
    navigation::JacobianHomingSettings fixed, old, noFade, literal;
    old.literalRotationPrediction = true;
    old.rhoFade = 0.0;
    noFade.rhoFade = 0.0;
    literal.literalRotationPrediction = true;
    const int okFixed = runAll(fixed, maxLat, maxHd);
    qInfo("fixed: %d of 20 docked, max |lateral| %.4f m, max |heading| %.2f deg", okFixed, maxLat,
          maxHd);
    QCOMPARE(okFixed, 20);
    QVERIFY2(maxLat <= 0.003 && maxHd <= 1.0, qPrintable(QString("%1 %2").arg(maxLat).arg(maxHd)));
    // Negative controls. The old controller on start 4: stalls.
    QCOMPARE(runAll(old, maxLat, maxHd, 4), 0);
    qInfo("old controller, start 4: heading %.2f deg", maxHd);
    QVERIFY(maxHd > 2.0);
    // Either half of the fix alone is not enough: without the fade the robot stops a degree
    // off (gain eq. 4.9 -> 0 loses against the bearing term); with the gained prediction the
    // heading leaks into v_Rx and the lateral error stays several mm.
    const int okNoFade = runAll(noFade, maxLat, maxHd);
    qInfo("no fade: %d of 20 docked (max |heading| %.2f deg)", okNoFade, maxHd);
    QVERIFY(okNoFade <= 15);
    runAll(literal, maxLat, maxHd);
    qInfo("gained prediction: max |lateral| %.4f m", maxLat);
    QVERIFY(maxLat > 0.005);
  }

  void homingInterfaceOnTheTemplate() {
    // Controller (a) behind the HomingControl interface (homing_jacobian_controller.h) with the
    // station's template: the pairs name their marker (templateIndex), the kinematic rig
    // drives the unicycle with its commands. Negative control: the same pairs without marker
    // identities are refused (holds, zero twist).
    const auto s = station(world_);
    const auto goal = s.dockingPose(kStandoff);
    std::array<navigation::PlanePoint, 4> ref{};
    QVERIFY(docking_rig::project(s, goal, ref));
    navigation::JacobianHomingControl control(s.tmpl());
    QCOMPARE(control.kind(), navigation::HomingController::Jacobian);
    QCOMPARE(control.minimumFeatures(), 4);
    geometry::RobotPose pose{goal.x - 1.0, goal.z + 0.15, goal.theta - 8 * M_PI / 180};
    bool converged = false;
    for (int i = 0; i < 400 && !converged; ++i) {
      std::array<navigation::PlanePoint, 4> f{};
      QVERIFY(docking_rig::project(s, pose, f));
      navigation::HomingStepInput in;
      for (int m = 0; m < 4; ++m) {
        navigation::HomingPair p;
        p.xCur = f[std::size_t(m)].x;
        p.yCur = f[std::size_t(m)].y;
        p.xRef = ref[std::size_t(m)].x;
        p.yRef = ref[std::size_t(m)].y;
        p.templateIndex = m;
        in.pairs.push_back(p);
      }
      navigation::HomingPair stray;  // a natural feature among the markers: ignored
      stray.xCur = stray.xRef = 0.3;
      in.pairs.push_back(stray);
      if (i == 0) {
        auto anonymous = in;
        for (auto& p : anonymous.pairs) p.templateIndex = -1;
        navigation::JacobianHomingControl other(s.tmpl());
        const auto refused = other.step(anonymous);
        qInfo("without marker identities: %s", refused.reason.c_str());
        QVERIFY(!refused.valid && refused.twist.v == 0.0 && refused.twist.omega == 0.0);
      }
      const auto cmd = control.step(in);
      QVERIFY2(cmd.valid, cmd.reason.c_str());
      QVERIFY(std::abs(cmd.twist.v) <= 0.2 + 1e-12 && std::abs(cmd.twist.omega) <= 0.5 + 1e-12);
      QCOMPARE(int(cmd.errors.size()), int(control.errorNames().size()));
      converged = cmd.converged;
      pose.x += 0.1 * cmd.twist.v * std::sin(pose.theta);
      pose.z += 0.1 * cmd.twist.v * std::cos(pose.theta);
      pose.theta += 0.1 * cmd.twist.omega;
    }
    const double lat = pose.z - goal.z,
                 hd = geometry::wrapAngle(pose.theta - goal.theta) * 180 / M_PI;
    qInfo("through HomingControl: converged %d, lateral %.4f m, heading %.2f deg", converged, lat,
          hd);
    QVERIFY(converged);
    QVERIFY(std::abs(lat) <= 0.01 && std::abs(hd) <= 1.0);
    QCOMPARE(control.templateSelections(), 1);
  }

  // --- detector on rendered images ---------------------------------------------------------
  void detectorOnRenderedImages() {
    auto renderer = simosg::createOsgRenderService(world_);
    const auto s = station(world_);
    const auto goal = s.dockingPose(kStandoff);
    const auto& k = world_.robot.perspective;
    navigation::DockingMarkerDetector det(worldTemplate(world_), k);
    std::vector<double> errors;
    int found = 0, views = 0;
    double depthError = 0.0;
    for (double back : {0.0, 0.5, 1.0, 1.6})
      for (double lat : {-0.3, 0.0, 0.3})
        for (double hd : {-20.0, 15.0}) {
          const geometry::RobotPose r{goal.x - back, goal.z + lat, goal.theta + hd * M_PI / 180};
          auto [pan, tilt] = lookAtDock(world_, s, r);
          pan += 0.1;  // not centred
          const auto wMc = cameraPose(world_, r, pan, tilt);
          const cv::Mat img = renderer->renderPerspective(wMc, k);
          ++views;
          const auto d = det.detect(img, pan, tilt);
          if (!d.found) {
            qInfo("back %.1f lat %+.1f hd %+.0f: %s", back, lat, hd, d.reason.c_str());
            continue;
          }
          ++found;
          // The template's depth from its virtual-plane points against the true depth of the
          // markers' centre ahead of the pan-tilt point (0.1 m ahead of the axle).
          Eigen::Vector3d centre = Eigen::Vector3d::Zero();
          for (int i = 0; i < 4; ++i) centre += s.marker(i) / 4.0;
          const double depth =
              (centre.x() - r.x) * std::sin(r.theta) + (centre.z() - r.z) * std::cos(r.theta) - 0.1;
          const double seen = navigation::templateDepth(det.dockingTemplate(), d.virtualPoints);
          depthError = std::max(depthError, std::abs(seen / depth - 1.0));
          for (int i = 0; i < 4; ++i) {  // labelled position: the marker centre projected
            const Eigen::Vector3d p = wMc.inverse() * s.marker(i);
            const double u = k.fx * p.x() / p.z() + k.cx, v = k.fy * p.y() / p.z() + k.cy;
            errors.push_back(
                std::hypot(d.pixels[std::size_t(i)].x - u, d.pixels[std::size_t(i)].y - v));
          }
        }
    std::sort(errors.begin(), errors.end());
    const double med = errors[errors.size() / 2], mx = errors.back();
    qInfo("detector: %d of %d rendered views, marker pixel error median %.3f px, max %.3f px",
          found, views, med, mx);
    qInfo("template depth from the virtual plane: worst %.1f %% off", depthError * 100);
    QCOMPARE(found, views);
    // Short by about cos(bearing) off the robot's axis: 0.52 m for 0.69 m, 38 deg to the side.
    QVERIFY2(depthError <= 0.3, qPrintable(QString::number(depthError)));
    QVERIFY2(med <= 0.5, qPrintable(QString::number(med)));
    QVERIFY2(mx <= 1.5, qPrintable(QString::number(mx)));

    // From farther back (like "corridor z 16", 5 m away through door 4) the template is still
    // found, and its depth says it is too far to dock from (maxDockingDepth 2.5 m).
    int farFound = 0;
    for (double back : {2.5, 3.0, 3.5, 4.0}) {
      const geometry::RobotPose far{goal.x - back, goal.z, goal.theta};
      const auto [pan, tilt] = lookAtDock(world_, s, far);
      const auto d =
          det.detect(renderer->renderPerspective(cameraPose(world_, far, pan, tilt), k), pan, tilt);
      if (!d.found) continue;
      ++farFound;
      const double depth = navigation::templateDepth(det.dockingTemplate(), d.virtualPoints);
      qInfo("%.1f m back: template depth %.2f m", back, depth);
      QVERIFY(depth > 2.5);
    }
    QVERIFY(farFound >= 1);

    // Negative controls: a mirrored template (the lowered marker on the other side), a view
    // without the dock.
    auto mirrored = worldTemplate(world_);
    std::swap(mirrored.markers[2].y, mirrored.markers[3].y);
    navigation::DockingMarkerDetector wrong(mirrored, k);
    const geometry::RobotPose r{goal.x - 0.5, goal.z, goal.theta};
    const auto [pan, tilt] = lookAtDock(world_, s, r);
    const cv::Mat img = renderer->renderPerspective(cameraPose(world_, r, pan, tilt), k);
    QVERIFY(det.detect(img, pan, tilt).found);
    const auto w = wrong.detect(img, pan, tilt);
    qInfo("mirrored template: %s", w.reason.c_str());
    QVERIFY(!w.found);
    const cv::Mat away = renderer->renderPerspective(cameraPose(world_, r, pan + M_PI, 0.0), k);
    const auto none = det.detect(away, pan + M_PI, 0.0);
    qInfo("facing away: %s", none.reason.c_str());
    QVERIFY(!none.found && !none.reason.empty());
  }

  // --- closed loop in the simulator --------------------------------------------------------
  void docksInTheSimulator() {
    // The reference view is rendered and detected at the docking pose (makeDockingScene); the
    // runs see only images, odometry and joints; the oracle scores them.
    const auto scene = bench::makeDockingScene(kWorld, kStandoff);
    qInfo("reference view at pan %.1f deg, tilt %.1f deg", scene.refPan * 180 / M_PI,
          scene.refTilt * 180 / M_PI);
    for (const Start st : {Start{0.2, -10.0}}) {
      bench::DockingLegOptions o;
      o.seed = 7;
      o.lateral = st.lateral;
      o.headingDeg = st.headingDeg;
      o.workDir = tmp_.path().toStdString();
      const auto r = bench::runDockingLeg(scene, o);
      qInfo(
          "sim start lat %+.2f hd %+.0f: %s after %.1f s, lateral %.4f m, heading %.2f deg, "
          "longitudinal %.4f m, collisions %llu (%s)",
          st.lateral, st.headingDeg, r.outcome.c_str(), r.seconds, r.lateral, r.headingDeg,
          r.longitudinal, (unsigned long long)r.collisions, r.reason.c_str());
      QVERIFY2(r.outcome == "docked", r.reason.c_str());
      QVERIFY2(std::abs(r.lateral) <= 0.02, qPrintable(QString::number(r.lateral)));
      QVERIFY2(std::abs(r.headingDeg) <= 2.0, qPrintable(QString::number(r.headingDeg)));
      QCOMPARE(r.collisions, std::uint64_t(0));
    }
  }

  // Started 0.43 m behind the docking pose with 9 cm of lateral error (where the course of the
  // seed-1 route handed over, docs/missions.md), controller (a) turned 45 deg and lost the
  // template. Backing off into the basin first, it docks; the control without the back-off fails.
  void shortStartBacksOffFirst() {
    const auto scene = bench::makeDockingScene(kWorld, kStandoff);
    for (const bool backOff : {true, false}) {
      bench::DockingLegOptions o;
      o.seed = 7;
      o.back = 0.43;
      o.lateral = 0.09;
      o.headingDeg = 2.0;
      o.workDir = tmp_.path().toStdString();
      auto bs = bench::dockingBehaviourSettings(scene);
      if (!backOff) bs.minStartGap = 0.0;
      o.behaviour = bs;
      const auto r = bench::runDockingLeg(scene, o);
      qInfo("short start, back-off %d: %s after %.1f s, lateral %.4f m, heading %.2f deg (%s)",
            int(backOff), r.outcome.c_str(), r.seconds, r.lateral, r.headingDeg, r.reason.c_str());
      if (backOff) {
        QVERIFY2(r.outcome == "docked", r.reason.c_str());
        QVERIFY2(std::abs(r.lateral) <= 0.02, qPrintable(QString::number(r.lateral)));
        QVERIFY2(std::abs(r.headingDeg) <= 2.0, qPrintable(QString::number(r.headingDeg)));
        QCOMPARE(r.collisions, std::uint64_t(0));
      } else {
        QVERIFY2(r.outcome != "docked", r.reason.c_str());
      }
    }
  }

  void formerStallDocksInTheSimulator() {
    // Bench docking_final, seed 1, start 16 (+1.2 cm, -2.0 deg, run seed 1016): the old
    // controller stalled there at the goal depth with 4-6 deg heading and timed out; now it
    // docks. Negative control: the old controller (gained rotation prediction, no fade) on the
    // same start and seed does not dock within 25 s (the fixed one needs about 16 s).
    const auto scene = bench::makeDockingScene(kWorld, kStandoff);
    for (const bool oldController : {false, true}) {
      bench::DockingLegOptions o;
      o.seed = 1016;
      o.lateral = 0.011974923895388512;
      o.headingDeg = -2.0325897566935218;
      o.workDir = tmp_.path().toStdString();
      if (oldController) {
        o.controller.literalRotationPrediction = true;
        o.controller.rhoFade = 0.0;
        o.timeout = 25.0;
      }
      const auto r = bench::runDockingLeg(scene, o);
      qInfo("%s controller: %s after %.1f s, lateral %.4f m, heading %.2f deg (%s)",
            oldController ? "old" : "fixed", r.outcome.c_str(), r.seconds, r.lateral, r.headingDeg,
            r.reason.c_str());
      const bool docked = r.outcome == "docked" && std::abs(r.lateral) <= 0.02 &&
                          std::abs(r.headingDeg) <= 2.0 && r.collisions == 0;
      QVERIFY2(docked != oldController, r.reason.c_str());
    }
  }
};

QTEST_GUILESS_MAIN(TestDocking)
#include "test_docking.moc"
