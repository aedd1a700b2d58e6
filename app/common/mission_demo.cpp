#include "mission_demo.h"

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>

#include "app_paths.h"
#include "behaviour_task.h"
#include "docking_route.h"
#include "gripper_alignment.h"
#include "mission_behaviours.h"
#include "mission_demo_monitor.h"
#include "mission_host.h"
#include "mission_task.h"
#include "perception_task.h"
#include "scripted_drive.h"
#include "visnav/geometry/planar_transform.h"
#include "visnav/geometry/robot_pose.h"
#include "visnav/navigation/place_loader.h"
#include "visnav/sim/simulator_oracle.h"
#include "visnav/sim/world_loader.h"
#include "visnav/store/map_repository.h"

namespace visnav::app {
namespace {

using namespace route;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kDoorClearance = 0.05;  // m: lateral start offset in a doorway, at most

/// Lock-step: a wall-clock device deadline would only measure the machine's load (the renderer
/// and SIFT share the cores), not the simulated devices; 10 Hz cameras are plenty here.
SimSessionOptions lockStep(SimSessionOptions so) {
  if (!so.realtime) {
    so.engine.deviceDeadline = std::chrono::seconds(5);
    so.engine.cameraPeriod = std::chrono::milliseconds(100);
  }
  return so;
}

nlohmann::json poseJson(const geometry::RobotPose& p) {
  return {{"x", p.x}, {"z", p.z}, {"theta_deg", p.theta / kDeg}};
}

std::string outcomeName(mission::MissionState s) {
  if (s == mission::MissionState::Done) return "arrived";
  if (s == mission::MissionState::Aborted) return "aborted";
  return "failed";
}

}  // namespace

TaughtDemoRoute teachMissionDemo(const MissionDemoOptions& o, const std::filesystem::path& dbPath) {
  if (o.demo != "docking")
    throw std::runtime_error("mission: unknown demo '" + o.demo + "' (known: docking)");
  // The part of the route between --from and --to (all of it by default), checked before
  // anything is written.
  const auto route = dockingRoute();
  const auto names = waypointNames(route);
  const std::size_t first = waypointIndex(names, o.from, 0);
  const std::size_t last = waypointIndex(names, o.to, route.size() - 1);
  if (last <= first)
    throw std::runtime_error("mission demo: '" + names[last] + "' is not after the start '" +
                             names[first] + "' on the route");
  auto db = store::Database::open(dbPath);
  store::MapRepository maps(db);
  TaughtDemoRoute out;
  out.database = dbPath;
  const auto name = maps.freeMapName("docking route");
  out.mapId = maps.createMap(name, "taught by visnav-cli mission --demo docking");

  SimSessionOptions so = lockStep(o.session);
  so.seed = 1;  // the same taught route for every seed
  so.teachDatabase = dbPath;
  // Images too: the docking reference is the template found in the goal's taught image.
  so.teach.storeImages = true;
  so.engine.stopAfter = hardware::fromSeconds(400.0);
  auto s = [&] {
    try {
      return openSimSession(so);
    } catch (...) {  // a world that does not load keeps no empty map either
      maps.deleteMap(out.mapId);
      throw;
    }
  }();
  auto& eng = *s.engine;
  s.teach->startTeaching({out.mapId, name, std::nullopt});
  sim::SimulatorOracle oracle(*s.simulation);
  std::vector<TeachLeg> legs{{driveTo(route, first), route[first].capture}};
  legs.insert(legs.end(), route.begin() + std::ptrdiff_t(first) + 1,
              route.begin() + std::ptrdiff_t(last) + 1);
  const std::size_t expected = legs.size();
  ScriptedDrive drive(eng, std::move(legs), s.teach.get(),
                      [&oracle] { return oracle.groundTruth(); });
  const auto* interrupted = o.interrupted;
  bool done = false;
  eng.addTask("teach-drive", hardware::Duration(0), [&](const engine::CycleContext& c) {
    if (done) return;
    if ((interrupted && interrupted->load()) || !drive.error.empty()) {
      eng.emergencyStop();
      eng.post(engine::Shutdown{});
      done = true;
      return;
    }
    const auto before = drive.captured.size();
    const bool finished = drive.step(c);
    if (drive.captured.size() > before) {
      out.truths.push_back(oracle.groundTruth().pose);
      const auto& k = drive.captured.back();
      std::cerr << "teach: waypoint " << drive.captured.size() << " '" << k.name << "' node "
                << k.nodeId << (k.ok ? "" : " FAILED: " + k.error) << "\n";
    }
    if (finished) {
      done = true;
      eng.post(engine::Shutdown{});
    }
  });
  const auto wall0 = std::chrono::steady_clock::now();
  eng.start();
  eng.waitUntilStopped();
  out.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  s.teach->stopTeaching();
  // A teach that did not drive the whole route leaves no half-taught map behind.
  const auto failed = [&](const std::string& why) {
    maps.deleteMap(out.mapId);
    return std::runtime_error("mission demo: " + why + " (the map '" + name + "' was not kept)");
  };
  if (!drive.error.empty()) throw failed("teaching: " + drive.error);
  if (interrupted && interrupted->load()) throw failed("interrupted");
  if (drive.captured.size() != expected)
    throw failed("teaching ended after " + std::to_string(drive.captured.size()) + " of " +
                 std::to_string(expected) + " waypoints (" + eng.report().stopReason + ")");
  for (const auto& c : drive.captured) {
    out.nodes.push_back(c.nodeId);
    out.names.push_back(c.name);
  }
  if (!o.alignObject.empty()) {
    const auto w0 = std::chrono::steady_clock::now();
    // The products are taught where the teach drive ended: at the dock.
    for (const auto& t : teachWorkcellObjects(db, out.mapId, out.truths.back()))
      std::cerr << "teach: object '" << t.name << "': " << t.views
                << " reference views with the arm, cost model r " << std::setprecision(3)
                << t.rWithCriteria << " on held-out runs, object set " << t.objectSetId << "\n";
    out.wallSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  }
  return out;
}

nlohmann::json runMissionDemo(const MissionDemoOptions& o) {
  if (o.demo != "docking")
    throw std::runtime_error("mission: unknown demo '" + o.demo + "' (known: docking)");
  const bool temporary = o.database.empty();
  const auto dbPath = temporary ? std::filesystem::temp_directory_path() /
                                      ("visnav-mission-" + std::to_string(::getpid()) + "-" +
                                       std::to_string(o.session.seed) + ".db")
                                : o.database;
  struct Cleanup {
    std::filesystem::path p;
    bool on;
    ~Cleanup() {
      if (!on) return;
      std::error_code ec;
      for (const char* suffix : {"", "-wal", "-shm"})
        std::filesystem::remove(p.string() + suffix, ec);
    }
  } cleanup{dbPath, temporary};
  auto out = runMissionDemo(o, teachMissionDemo(o, dbPath));
  out["database"] = temporary ? "" : dbPath.string();
  return out;
}

namespace {

/// Where this seed's mission starts: an offset from the start waypoint, lateral (across its
/// heading, + = left) and in heading, and the scripted drive that puts the robot there.
struct DemoStart {
  double lateral = 0.0, headingDeg = 0.0;
  std::vector<TeachLeg> approach;
};

DemoStart demoStart(const std::vector<TeachLeg>& route, std::size_t routeFrom, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> lateral(-0.5, 0.5), heading(-15.0, 15.0);
  DemoStart d;
  d.lateral = lateral(rng);
  d.headingDeg = heading(rng);
  // A start in a doorway (0.9 m wide, robot radius 0.25 m) cannot be 0.5 m off its centre or
  // 15 deg off its heading: the sidestep pushes the robot into a post, and the first metre
  // forward into the open door's leaf, and the simulator pins it there. There both offsets
  // are scaled to the door's clearance (+-0.05 m, +-1.5 deg).
  const bool doorStart = routeFrom > 0 && route[routeFrom].capture &&
                         route[routeFrom].capture->nodeType == store::NodeType::Door;
  if (doorStart) {
    d.lateral *= kDoorClearance / 0.5;
    d.headingDeg *= kDoorClearance / 0.5;
  }
  const double dLat = d.lateral, dHead = d.headingDeg;
  if (routeFrom == 0) {
    // Into room 0 through the middle of door 0 (z 1.55-2.45: offset before the door, the robot
    // would drive into a post), then the lateral offset along z inside the room (+ = +z, the
    // left of the start heading -x), then the turn to face the door with the heading offset.
    d.approach.push_back(
        {{forward(2.0), turn(90.0), forward(3.0), turn(dLat >= 0 ? -90.0 : 90.0),
          forward(std::abs(dLat)), turn((dLat >= 0 ? 90.0 : -90.0) + 180.0 + dHead)},
         std::nullopt});
  } else {  // the taught drive up to the start waypoint, then a sidestep and the heading offset
    TeachLeg leg{driveTo(route, routeFrom), std::nullopt};
    for (const auto& seg : {turn(dLat >= 0 ? 90.0 : -90.0), forward(std::abs(dLat)),
                            turn((dLat >= 0 ? -90.0 : 90.0) + dHead)})
      leg.drive.push_back(seg);
    d.approach.push_back(std::move(leg));
  }
  return d;
}

/// The mission's tasks on the session's engine: localization (2 Hz, once launched), the
/// behaviours (10 Hz) with the registered layers, and the executor with its run recorder.
struct MissionWiring {
  std::shared_ptr<std::atomic<bool>> launched;  ///< localization runs once this is set
  std::shared_ptr<mission::RegistryBehaviourFactory> factory;
  std::shared_ptr<MissionTask> mission;
  mission::MissionRunRecorder* recorder = nullptr;  ///< owned by `mission`
};

MissionWiring wireMission(SimSession& s, const MissionDemoOptions& o,
                          const TaughtDemoRoute& taught) {
  auto db = store::Database::open(taught.database, store::OpenMode::MustExist);
  const auto graph = store::MapRepository(db).graph(taught.mapId);
  auto places = navigation::loadPlaces(db, taught.mapId);
  auto& eng = *s.engine;
  MissionWiring w;
  auto localization = std::make_shared<LocalizationTask>(missionLocalizer(
      graph, std::move(places.places),
      sim::loadWorld(o.session.world.empty() ? defaultWorldFile() : o.session.world).robot.omni));
  // Localization (omni features, on its own thread) at 2 Hz (NavigationSchedule), and only once
  // the mission is launched: during the scripted approach nobody needs it.
  w.launched = std::make_shared<std::atomic<bool>>(false);
  localization->setLockStep(eng.clock().isSimulated());
  eng.addTask("localization", std::chrono::milliseconds(500),
              [localization, launched = w.launched](const engine::CycleContext& c) {
                if (launched->load()) (*localization)(c);
              });
  eng.addTask(
      "localization.collect", hardware::Duration(0),
      [localization](const engine::CycleContext& c) { localization->collect(c); },
      engine::TaskKind::LockStepWait);
  auto behaviour = std::make_shared<BehaviourTask>(
      eng, std::make_shared<navigation::SubsumptionArbiter>(), "mission");
  eng.addTask("navigation", std::chrono::milliseconds(100),
              [behaviour](const engine::CycleContext& c) { (*behaviour)(c); });
  w.factory =
      std::make_shared<mission::RegistryBehaviourFactory>(navigation::TopologicalGraph(graph));
  if (o.navigationBehaviours) {
    auto context =
        missionBehaviourContext(o.session.world, taught.database, taught.mapId, s.perception);
    context.leaveOut = o.leaveOut;
    context.homingController = o.homingController;
    context.homingCompensateAge = o.homingCompensateAge;
    if (o.engageMatches) context.engageMatches = *o.engageMatches;
    if (o.engageFraction) context.engageFraction = *o.engageFraction;
    missionBehaviours(context)(*w.factory);
  }
  if (o.behaviours) o.behaviours(*w.factory);
  auto executor =
      std::make_unique<mission::MissionExecutor>(navigation::TopologicalGraph(graph), w.factory);
  auto recorder = std::make_unique<mission::MissionRunRecorder>(
      store::Database::open(taught.database, store::OpenMode::MustExist), taught.mapId);
  w.recorder = recorder.get();
  w.mission = std::make_shared<MissionTask>(eng, behaviour, localization, std::move(executor),
                                            std::move(recorder));
  eng.addTask("mission", std::chrono::milliseconds(100),
              [mission = w.mission](const engine::CycleContext& c) { (*mission)(c); });
  return w;
}

}  // namespace

nlohmann::json runMissionDemo(const MissionDemoOptions& o, const TaughtDemoRoute& taught) {
  const auto route = dockingRoute();
  const std::size_t fromIndex = waypointIndex(taught.names, o.from, 0);
  const std::size_t goalIndex = waypointIndex(taught.names, o.to, taught.nodes.size() - 1);
  if (goalIndex <= fromIndex)
    throw std::runtime_error("mission demo: '" + taught.names[goalIndex] +
                             "' is not after the start '" + taught.names[fromIndex] +
                             "' on the route");
  const auto start = demoStart(
      route, waypointIndex(waypointNames(route), taught.names[fromIndex], 0), o.session.seed);
  const auto goal = taught.nodes[goalIndex];

  SimSessionOptions so = lockStep(o.session);
  so.teachDatabase.clear();
  // Nothing in a mission reads the pan-tilt flow (only the GUI's perception panel draws it):
  // the headless mission does not compute it (about 7 ms of every perception run).
  so.perception.products.panTiltFlow = false;
  so.engine.stopAfter = hardware::fromSeconds(o.missionTimeLimit + 200.0);
  auto s = openSimSession(so);
  auto& eng = *s.engine;
  const auto wiring = wireMission(s, o, taught);

  sim::SimulatorOracle oracle(*s.simulation);
  ScriptedDrive drive(eng, start.approach, nullptr, [&oracle] { return oracle.groundTruth(); });
  MissionDemoMonitor monitor(eng, drive, oracle, *wiring.mission, goal,
                             [&] {
                               s.perception->require("mission", true);
                               wiring.launched->store(true);
                               wiring.mission->launch({goal});
                             },
                             {o.missionTimeLimit, o.traceLayers, o.interrupted});
  eng.addTask("mission-demo", hardware::Duration(0),
              [&monitor](const engine::CycleContext& c) { monitor(c); });
  const auto wall0 = std::chrono::steady_clock::now();
  eng.start();
  eng.waitUntilStopped();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count() +
      taught.wallSeconds;
  const auto& status = monitor.status();
  if (!monitor.finished() || !status)
    throw std::runtime_error("mission demo: the mission did not end (" + eng.report().stopReason +
                             ")");

  // Ground truth (SimulatorOracle only): the final pose against the pose the goal was taught at.
  const auto& final = monitor.final();
  const auto& g = taught.truths[goalIndex];
  // Lateral = across the taught heading (x of the final pose in the goal's frame, docs/frames.md).
  const auto residual = geometry::relativePose(g, final.pose);
  const double lateralError = std::abs(residual.x);
  const double headingError = std::abs(residual.theta) / kDeg;
  const auto collisions = final.collisions - monitor.collisionsAtLaunch();
  const auto runId = wiring.mission->storedRuns().back();
  store::MissionRunNumbers measured;
  measured.finalLateralErrorMetres = lateralError;
  measured.finalHeadingErrorDegrees = headingError;
  measured.collisions = static_cast<std::int64_t>(collisions);
  // Mobile manipulation: the arm's step once the robot has docked; its failure fails the run.
  std::string outcome = outcomeName(status->state), reason = status->reason;
  nlohmann::json alignment = nullptr;
  if (!o.alignObject.empty() && status->state == mission::MissionState::Done) {
    GripperAlignmentOptions a;
    a.object = o.alignObject;
    a.onTable = o.onTable;
    a.seed = o.session.seed;
    alignment = alignAfterRun(*wiring.recorder, runId, a, final.pose);
    const std::string line = gripperAlignmentLine(alignment);
    std::cerr << "mission: " << line << "\n";
    if (alignment["outcome"] != "aligned") {
      outcome = "failed";
      reason = line;
    }
  }
  wiring.recorder->addMeasuredNumbers(runId, measured);

  nlohmann::json out;
  out["demo"] = o.demo;
  out["world"] = o.session.world.empty() ? "office" : o.session.world.filename().string();
  out["seed"] = o.session.seed;
  out["outcome"] = outcome;
  out["reason"] = reason;
  out["alignment"] = alignment;
  out["duration_s"] = status->numbers.durationSeconds;
  out["distance_m"] = status->numbers.distanceMetres;
  out["distance_true_m"] = final.distanceDriven - monitor.distanceAtLaunch();
  out["final_lateral_error_m"] = lateralError;
  out["final_heading_error_deg"] = headingError;
  out["collisions"] = collisions;
  out["min_ttc_s"] = status->numbers.minTtcSeconds ? nlohmann::json(*status->numbers.minTtcSeconds)
                                                   : nlohmann::json(nullptr);
  out["start_offset"] = {{"lateral_m", start.lateral}, {"heading_deg", start.headingDeg}};
  out["edges"] = status->legs;
  // A mission that failed in its final homing has traversed every edge (its leg is -1 then).
  out["edges_done"] =
      status->state == mission::MissionState::Done ? status->legs : status->legsDone;
  out["taught_nodes"] = taught.nodes.size();
  out["from"] = taught.names[fromIndex];
  out["to"] = taught.names[goalIndex];
  out["goal_taught_pose"] = poseJson(g);
  out["final_pose"] = poseJson(final.pose);
  out["behaviours_available"] = wiring.factory->names();
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : status->events) events.push_back(e.line());
  out["events"] = events;
  out["run_id"] = runId;
  out["stored"] = status->storeError.empty();
  out["wall_time_s"] = wall;
  out["database"] = taught.database.string();
  monitor.addTo(out);
  // Each scheduled task's share (the whole session, approach included): which one misses the
  // cycle-time target.
  nlohmann::json byTask = nlohmann::json::object();
  for (const auto& t : eng.report().tasks)
    byTask[t.name] = {{"runs", t.runs}, {"median", t.medianMs}, {"p95", t.p95Ms}, {"max", t.maxMs}};
  out["task_ms_by_task"] = byTask;
  return out;
}

std::string missionDemoSummary(const nlohmann::json& r) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(3);
  s << "VisNav mission demo '" << r["demo"].get<std::string>() << "' in "
    << r["world"].get<std::string>() << " (seed " << r["seed"] << ")\n";
  s << "  outcome          " << r["outcome"].get<std::string>() << ": "
    << r["reason"].get<std::string>() << "\n";
  s << "  edges            " << r["edges_done"] << " of " << r["edges"] << " done\n";
  s << "  duration         " << r["duration_s"].get<double>() << " s, distance "
    << r["distance_m"].get<double>() << " m (odometry)\n";
  s << "  final error      " << r["final_lateral_error_m"].get<double>() << " m lateral, "
    << std::setprecision(2) << r["final_heading_error_deg"].get<double>()
    << " deg heading, collisions " << r["collisions"] << "  (simulator ground truth)\n";
  s << "  engine cycle     " << r["cycle_ms_median"].get<double>() << " ms median, "
    << r["cycle_ms_p95"].get<double>() << " ms p95 (work per cycle, this machine)\n";
  s << "  engine tasks     " << r["task_ms_median"].get<double>() << " ms median, "
    << r["task_ms_p95"].get<double>()
    << " ms p95 (the cycle without device reads, rendering and lock-step waits)\n";
  if (r.contains("task_ms_by_task")) {
    s << "  by task (p95)   ";
    s.precision(1);
    for (const auto& [name, t] : r["task_ms_by_task"].items())
      if (t["p95"].get<double>() >= 1.0)
        s << " " << name << " " << t["p95"].get<double>() << " ms;";
    s << "  (tasks under 1 ms left out)\n";
    s.precision(3);
  }
  std::string avail;
  for (const auto& b : r["behaviours_available"])
    avail += (avail.empty() ? "" : ", ") + b.get<std::string>();
  if (r.contains("layer_seconds") && !r["layer_seconds"].empty()) {
    s << "  motors held by  ";
    s.precision(1);
    for (const auto& [layer, secs] : r["layer_seconds"].items())
      s << " " << layer << " " << secs.get<double>() << " s;";
    s << "\n";
  }
  s << "  behaviours       " << (avail.empty() ? "none in this build" : avail) << "\n";
  if (r.contains("alignment") && r["alignment"].is_object()) {
    const auto& a = r["alignment"];
    s << "  gripper          " << gripperAlignmentLine(a) << "\n";
    s << "  recognition      ";
    for (const auto& [name, share] : a["similarity"].items())
      s << name << " " << std::setprecision(2) << share.get<double>() << "  ";
    s << "(share of the arm camera's features matched)\n";
  }
  return s.str();
}

}  // namespace visnav::app
