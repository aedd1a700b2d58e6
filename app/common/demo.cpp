#include "demo.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "app_paths.h"
#include "frame_digest.h"
#include "visnav/engine/drive_script.h"
#include "visnav/store/database.h"

namespace visnav::app {

namespace {

nlohmann::json poseJson(const geometry::RobotPose& p) {
  return {{"x", p.x}, {"z", p.z}, {"theta_deg", p.theta * 180.0 / std::numbers::pi}};
}

}  // namespace

nlohmann::json runDemo(const DemoOptions& options) {
  const auto scriptFile = options.driveScript.empty() ? defaultDriveScript() : options.driveScript;
  const auto script = engine::DriveScript::load(scriptFile);
  const double end = script.duration() + options.settleSeconds;

  // The operator's database is created on first start (docs/frames.md has no say here:
  // store/default_path.h), and every run leaves an event in it.
  auto db = store::Database::open(options.database.empty() ? store::defaultDatabasePath() : options.database);

  SimSessionOptions so = options.session;
  so.engine.stopAfter = hardware::fromSeconds(end);
  auto session = openSimSession(so);
  auto& eng = *session.engine;
  std::optional<hardware::Time> start;
  const auto* interrupted = options.interrupted;
  eng.addTask("drive-script", hardware::Duration(0), [&eng, &script, &start, interrupted](const engine::CycleContext& c) {
    if (interrupted && interrupted->load()) {
      eng.emergencyStop();
      eng.post(engine::Shutdown{});
      return;
    }
    if (!start) start = c.now;
    // A teleop source repeating its command every cycle, as a held key or joystick does.
    if (auto seg = script.at(hardware::toSeconds(c.now - *start))) {
      eng.post(engine::TeleopTwist{seg->twist});
      eng.post(engine::PanTiltRates{seg->panRate, seg->tiltRate});
    }
  });

  const auto wall0 = std::chrono::steady_clock::now();
  eng.start();
  eng.waitUntilStopped();
  const double wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  const auto report = eng.report();
  const auto t = eng.telemetry();
  nlohmann::json out;
  out["world"] = (so.world.empty() ? defaultWorldFile() : so.world).filename().string();
  out["drive_script"] = scriptFile.filename().string();
  out["seed"] = so.seed;
  out["clock"] = so.realtime ? "wall" : "lockstep";
  out["sim_time_s"] = hardware::toSeconds(t->time);
  out["cycles"] = report.cycles;
  out["final_odometry"] = poseJson(t->odometry.pose);
  if (t->groundTruth) {
    out["final_ground_truth"] = poseJson(t->groundTruth->pose);
    out["distance_driven_m"] = t->groundTruth->distanceDriven;
    out["collisions"] = t->groundTruth->collisions;
    out["odometry_error_m"] = geometry::distance(t->odometry.pose, t->groundTruth->pose);
  }
  out["frames_rendered"] = report.framesRendered;
  nlohmann::json digests = nlohmann::json::object();
  for (const auto& f : t->frames) {
    if (!f.frame.image.empty()) digests[f.camera] = frameDigest(f.frame.image);
  }
  out["last_frame_digest"] = digests;
  if (!options.snapshotDir.empty()) {
    std::filesystem::create_directories(options.snapshotDir);
    for (const auto& f : t->frames) {
      const auto file = options.snapshotDir / (f.camera + ".png");
      if (!f.frame.image.empty() && !cv::imwrite(file.string(), f.frame.image))
        throw std::runtime_error(file.string() + ": cannot be written");
    }
  }
  out["stop_reason"] = report.stopReason;
  out["mean_cycle_ms"] = report.meanCycleMs;
  out["p99_cycle_ms"] = report.p99CycleMs;
  out["max_cycle_ms"] = report.maxCycleMs;
  out["wall_time_s"] = wallSeconds;
  out["render_platform"] = session.renderPlatform;
  out["database"] = db.path().string();
  // Where the files came from: the package check (packaging/check-package.sh) asserts that an
  // installed visnav-cli uses its own plugin directory and resources.
  namespace fs = std::filesystem;
  out["plugin_file"] = session.pluginFile;
  out["world_file"] = fs::weakly_canonical(so.world.empty() ? defaultWorldFile() : so.world).string();
  out["drive_script_file"] = fs::weakly_canonical(scriptFile).string();

  std::ostringstream note;
  note << "demo " << out["drive_script"].get<std::string>() << ": " << report.cycles << " cycles, "
       << out.value("distance_driven_m", 0.0) << " m driven"
       << (report.stopReason.empty() ? "" : ", stopped: " + report.stopReason);
  db.appendEvent(t->time.count(), report.stopReason.empty() ? store::EventLevel::Info : store::EventLevel::Warning,
                 "demo", note.str());
  return out;
}

std::string demoSummary(const nlohmann::json& r) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(3);
  auto pose = [](const nlohmann::json& p) {
    std::ostringstream o;
    o.setf(std::ios::fixed);
    o.precision(3);
    o << "x " << p["x"].get<double>() << " m, z " << p["z"].get<double>() << " m, theta "
      << std::setprecision(1) << p["theta_deg"].get<double>() << " deg";
    return o.str();
  };
  s << "VisNav demo: " << r["drive_script"].get<std::string>() << " in " << r["world"].get<std::string>()
    << " (" << r["clock"].get<std::string>() << ", seed " << r["seed"] << ")\n";
  s << "  simulated time   " << r["sim_time_s"].get<double>() << " s in " << r["cycles"] << " cycles\n";
  s << "  odometry         " << pose(r["final_odometry"]) << "\n";
  if (r.contains("final_ground_truth")) {
    s << "  ground truth     " << pose(r["final_ground_truth"]) << "  (simulator only)\n";
    s << "  distance driven  " << r["distance_driven_m"].get<double>() << " m, odometry error "
      << r["odometry_error_m"].get<double>() << " m, collisions " << r["collisions"] << "\n";
  }
  s << "  frames rendered  " << r["frames_rendered"] << "\n";
  s << "  engine cycle     mean " << r["mean_cycle_ms"].get<double>() << " ms, p99 "
    << r["p99_cycle_ms"].get<double>() << " ms; wall time " << r["wall_time_s"].get<double>() << " s\n";
  if (!r["render_platform"].get<std::string>().empty())
    s << "  renderer         " << r["render_platform"].get<std::string>() << "\n";
  s << "  database         " << r["database"].get<std::string>() << "\n";
  if (!r["stop_reason"].get<std::string>().empty())
    s << "  STOPPED          " << r["stop_reason"].get<std::string>() << "\n";
  return s.str();
}

}  // namespace visnav::app
