#include "navigation_bench_docking_final.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>

#include "behaviour_task.h"
#include "bench_statistics.h"
#include "osg_render_service.h"
#include "reactive_scenario.h"
#include "session.h"
#include "visnav/navigation/docking_behaviour.h"
#include "visnav/sim/simulation.h"
#include "visnav/sim/world_loader.h"

namespace visnav::bench {

namespace {

using namespace std::chrono_literals;

Eigen::Vector3d faceNormal(const sim::DockingStation& d) {
  return {std::sin(d.yaw), 0, std::cos(d.yaw)};
}
Eigen::Vector3d faceX(const sim::DockingStation& d) {
  return {std::cos(d.yaw), 0, -std::sin(d.yaw)};
}

Eigen::Vector3d markerCentroid(const sim::DockingStation& d) {
  Eigen::Vector3d c(d.centre.x(), 0.5 * d.height, d.centre.y());
  c += (0.5 * d.size.y()) * faceNormal(d);
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (const auto& p : d.markers) m += p / double(d.markers.size());
  return c + m.x() * faceX(d) + m.y() * Eigen::Vector3d::UnitY();
}

Eigen::Isometry3d cameraPose(const sim::World& w, const geometry::RobotPose& r, double pan,
                             double tilt) {
  Eigen::Isometry3d rMp = Eigen::Isometry3d::Identity();  // docs/frames.md
  rMp.translate(Eigen::Vector3d(0.0, w.robot.panTiltHeight, w.robot.panTiltForward));
  rMp.rotate(Eigen::AngleAxisd(pan, Eigen::Vector3d::UnitY()));
  rMp.rotate(Eigen::AngleAxisd(-tilt, Eigen::Vector3d::UnitX()));
  const Eigen::Isometry3d pMc(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()));
  return geometry::toIsometry(r) * rMp * pMc;
}

}  // namespace

double DockingScene::lateral(const geometry::RobotPose& p) const {
  const auto x = faceX(world.docks.at(0));
  return (p.x - dockingPose.x) * x.x() + (p.z - dockingPose.z) * x.z();
}

double DockingScene::longitudinal(const geometry::RobotPose& p) const {
  const auto n = faceNormal(world.docks.at(0));
  return (p.x - dockingPose.x) * n.x() + (p.z - dockingPose.z) * n.z();
}

DockingScene makeDockingScene(const std::filesystem::path& worldFile, double standoff) {
  DockingScene s;
  s.world = sim::loadWorld(worldFile);
  if (s.world.docks.empty())
    throw std::runtime_error(worldFile.string() + ": the world has no docking station (docks)");
  const auto& d = s.world.docks.front();
  std::vector<navigation::PlanePoint> m;
  for (const auto& p : d.markers) m.push_back({p.x(), p.y()});
  s.tmpl = navigation::DockingTemplate::fromMarkers(m, d.markerRadius);
  const Eigen::Vector3d front = Eigen::Vector3d(d.centre.x(), 0, d.centre.y()) +
                                (0.5 * d.size.y() + standoff) * faceNormal(d);
  s.dockingPose = {front.x(), front.z(), std::atan2(-faceNormal(d).x(), -faceNormal(d).z())};
  // Gaze at the markers' centroid, within the head's tilt range.
  const Eigen::Vector3d p =
      geometry::toIsometry(s.dockingPose).inverse() * markerCentroid(d) -
      Eigen::Vector3d(0, s.world.robot.panTiltHeight, s.world.robot.panTiltForward);
  s.refPan = std::atan2(p.x(), p.z());
  s.refTilt = std::clamp(std::atan2(p.y(), std::hypot(p.x(), p.z())), s.world.robot.minTilt,
                         s.world.robot.maxTilt);
  auto renderer = simosg::createOsgRenderService(s.world);
  const auto& k = s.world.robot.perspective;
  const navigation::DockingMarkerDetector det(s.tmpl, k);
  std::string why;
  const auto ref = navigation::captureDockingReference(
      det, renderer->renderPerspective(cameraPose(s.world, s.dockingPose, s.refPan, s.refTilt), k),
      s.refPan, s.refTilt, &why);
  if (!ref) throw std::runtime_error("docking reference view: " + why);
  s.reference = *ref;
  return s;
}

engine::EngineConfig dockingLegEngine() {
  engine::EngineConfig e;
  e.cameraPeriod = kDockingStepPeriod;  // the behaviour's rate
  e.cameraSilence = 0ns;
  e.deviceDeadline = std::chrono::seconds(10);  // lock-step on a loaded machine
  return e;
}

navigation::DockingBehaviourSettings dockingBehaviourSettings(const DockingScene& scene) {
  navigation::DockingBehaviourSettings bs;
  bs.searchPan = scene.refPan;
  bs.searchTilt = scene.refTilt;
  bs.minTilt = scene.world.robot.minTilt;
  bs.maxTilt = scene.world.robot.maxTilt;
  return bs;
}

DockingLegRun runDockingLeg(const DockingScene& scene, const DockingLegOptions& o) {
  // The start as the world file's robot start.
  nlohmann::json j;
  std::ifstream(scene.world.file) >> j;
  j["texture_dir"] = scene.world.textureDir.string();
  const auto& d = scene.world.docks.front();
  const Eigen::Vector3d n = faceNormal(d), x = faceX(d);
  const double sx = scene.dockingPose.x + o.back * n.x() + o.lateral * x.x();
  const double sz = scene.dockingPose.z + o.back * n.z() + o.lateral * x.z();
  j["robot"]["start"] = {
      {"x", sx}, {"z", sz}, {"heading_deg", scene.dockingPose.theta * 180 / M_PI + o.headingDeg}};
  std::filesystem::create_directories(o.workDir);
  const auto file = o.workDir / ("docking-start-" + std::to_string(o.seed) + ".json");
  std::ofstream(file) << j.dump();

  app::SimSessionOptions so;
  so.world = file;
  so.seed = o.seed;
  so.engine = dockingLegEngine();
  so.engine.stopAfter = hardware::fromSeconds(o.timeout);
  so.recordTo = o.recordTo;
  so.recordRun = o.recordRun;
  so.recorder = o.recorder;
  auto session = app::openSimSession(so);
  auto& eng = *session.engine;
  auto docking = std::make_shared<navigation::DockingBehaviour>(
      navigation::DockingMarkerDetector(scene.tmpl, scene.world.robot.perspective),
      navigation::JacobianHomingController(scene.tmpl, o.controller), scene.reference,
      o.behaviour ? *o.behaviour : dockingBehaviourSettings(scene));
  auto task = std::make_shared<app::BehaviourTask>(
      eng,
      std::make_shared<navigation::SubsumptionArbiter>(
          std::vector<std::shared_ptr<navigation::Behaviour>>{docking}),
      "docking");
  DockingLegRun run;
  run.outcome = "timeout";
  eng.addTask("navigation", kDockingStepPeriod, [&](const engine::CycleContext& c) {
    (*task)(c);
    const auto dec = c.products.get<app::NavigationDecision>(app::kNavigationProduct);
    if (dec && session.recorder && dec->time == hardware::toSeconds(c.now))
      session.recorder->telemetry(telemetryLine(c, *dec));
    if (o.interrupt && o.interrupt->load()) {
      task->setEnabled(false);
      eng.post(engine::Shutdown{});
      return;
    }
    if (!dec || dec->decision.winner < 0 || run.outcome != "timeout") return;
    run.reason = dec->decision.output.reason;
    run.seconds = hardware::toSeconds(c.now);
    const auto p = dec->decision.output.progress;
    if (p == navigation::BehaviourProgress::Running) return;
    run.outcome = p == navigation::BehaviourProgress::Done ? "docked" : "failed";
    task->setEnabled(false);
    eng.post(engine::Shutdown{});
  });
  eng.start();
  eng.waitUntilStopped();
  if (session.recorder) {
    session.recorder->close();
    run.recording = session.recorder->status();
  }
  const auto gt = session.simulation->oracle().groundTruth();
  run.lateral = scene.lateral(gt.pose);
  run.longitudinal = scene.longitudinal(gt.pose);
  run.headingDeg = geometry::wrapAngle(gt.pose.theta - scene.dockingPose.theta) * 180 / M_PI;
  run.collisions = gt.collisions;
  return run;
}

void runDockingFinal(const NavigationBenchOptions& options, nlohmann::json& out) {
  const auto scene = makeDockingScene(options.worldFile);
  const int starts = options.starts > 0 ? options.starts : 20;
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> lat(-0.2, 0.2), hd(-10.0, 10.0);
  nlohmann::json runs = nlohmann::json::array();
  std::vector<double> lateral, heading;
  int success = 0;
  std::uint64_t collisions = 0;
  for (int i = 0; i < starts; ++i) {
    DockingLegOptions o;
    o.seed = options.seed * 1000 + std::uint64_t(i);
    o.lateral = lat(rng);
    o.headingDeg = hd(rng);
    o.workDir = options.workDir;
    const auto r = runDockingLeg(scene, o);
    const bool ok = r.outcome == "docked" && std::abs(r.lateral) <= 0.02 &&
                    std::abs(r.headingDeg) <= 2.0 && r.collisions == 0;
    success += ok ? 1 : 0;
    collisions += r.collisions;
    lateral.push_back(std::abs(r.lateral));
    heading.push_back(std::abs(r.headingDeg));
    runs.push_back({{"start_lateral_m", o.lateral},
                    {"start_heading_deg", o.headingDeg},
                    {"outcome", r.outcome},
                    {"seconds", r.seconds},
                    {"lateral_error_m", r.lateral},
                    {"longitudinal_error_m", r.longitudinal},
                    {"heading_error_deg", r.headingDeg},
                    {"collisions", r.collisions},
                    {"reason", r.reason}});
  }
  nlohmann::json part = {
      {"starts", starts},
      {"start_back_m", 1.0},
      {"start_lateral_range_m", 0.2},
      {"start_heading_range_deg", 10.0},
      {"success", success},
      {"lateral_error_median_m", median(lateral)},
      {"lateral_error_max_m",
       lateral.empty() ? 0.0 : *std::max_element(lateral.begin(), lateral.end())},
      {"heading_error_median_deg", median(heading)},
      {"heading_error_max_deg",
       heading.empty() ? 0.0 : *std::max_element(heading.begin(), heading.end())},
      {"collisions", collisions},
      {"runs", runs}};
  out["docking_final"] = part;
  // The docking leg only (the mission part owns docking_lateral_error_m / docking_success).
  out["docking_leg_lateral_error_m"] = median(lateral);
}

std::vector<std::string> checkDockingFinal(const nlohmann::json& out) {
  std::vector<std::string> failed;
  const auto& p = out.at("docking_final");
  const int starts = p.at("starts").get<int>();
  if (p.at("success").get<int>() < starts - starts / 20)
    failed.push_back("docking_final: " + std::to_string(p.at("success").get<int>()) + " of " +
                     std::to_string(starts) + " docked within 2 cm and 2 deg (need " +
                     std::to_string(starts - starts / 20) + ")");
  if (p.at("lateral_error_median_m").get<double>() > 0.02)
    failed.push_back("docking_final: median lateral error above 2 cm");
  if (p.at("collisions").get<std::uint64_t>() != 0) failed.push_back("docking_final: collisions");
  return failed;
}

}  // namespace visnav::bench
