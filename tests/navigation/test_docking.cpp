// Docking with visual homing controller (a) (thesis sec. 4.4.1, table 4.1) on the docking
// station's four markers of resources/worlds/default.json:
//  - controller on ideal (projected) markers: 9 starts 1 m behind the docking pose, +-0.2 m
//    lateral, +-10 deg heading, converge from image errors alone; negative controls: eq. 4.14
//    read literally and no lateral fusion do not dock, mis-ordered markers are refused;
//  - the marker detector on rendered pan-tilt images against the markers projected from the
//    world (pixel error), and a mirrored template it must refuse;
//  - closed loop in the simulator (sim-osg plugin, lock-step, BehaviourTask at 10 Hz), errors
//    against the SimulatorOracle, no collision.

#include <QtTest>
#include <opencv2/core.hpp>

#include "docking_kinematics.h"
#include "navigation_bench_docking_final.h"
#include "osg_render_service.h"
#include "visnav/navigation/docking_behaviour.h"
#include "visnav/sim/world_loader.h"

using namespace visnav;
using namespace std::chrono_literals;

namespace {

const std::filesystem::path kWorld =
    std::filesystem::path(VISNAV_SOURCE_DIR) / "resources" / "worlds" / "default.json";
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

  void fixedGainDoesNotSettle() {
    // Negative control for eq. 4.9: with k = 1 the heading term keeps acting on the small
    // distortion errors the lateral fusion leaves, and the image errors do not settle.
    const auto s = station(world_);
    const auto goal = s.dockingPose(kStandoff);
    navigation::JacobianHomingSettings set;
    set.adaptiveGain = false;
    int converged = 0;
    for (double lat : {-0.2, 0.0, 0.2})
      for (double hd : {-10.0, 0.0, 10.0}) {
        navigation::JacobianHomingController c(s.tmpl(), set);
        const auto r = docking_rig::run(
            c, s, goal, {goal.x - 1.0, goal.z + lat, goal.theta + hd * M_PI / 180}, 40.0);
        qInfo("fixed gain lat %+.2f hd %+.0f: converged %d, heading %.2f deg", lat, hd, r.converged,
              r.headingDeg);
        converged += r.converged ? 1 : 0;
      }
    QVERIFY2(converged <= 6, qPrintable(QString::number(converged)));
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

  // --- detector on rendered images ---------------------------------------------------------
  void detectorOnRenderedImages() {
    auto renderer = simosg::createOsgRenderService(world_);
    const auto s = station(world_);
    const auto goal = s.dockingPose(kStandoff);
    const auto& k = world_.robot.perspective;
    navigation::DockingMarkerDetector det(worldTemplate(world_), k);
    std::vector<double> errors;
    int found = 0, views = 0;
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
    QCOMPARE(found, views);
    QVERIFY2(med <= 0.5, qPrintable(QString::number(med)));
    QVERIFY2(mx <= 1.5, qPrintable(QString::number(mx)));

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
    for (const Start st : {Start{0.2, -10.0}, Start{-0.15, 8.0}}) {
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
};

QTEST_GUILESS_MAIN(TestDocking)
#include "test_docking.moc"
