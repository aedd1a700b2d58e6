#include "navigation_bench_docking_mission.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "mission_demo.h"

namespace visnav::bench {
namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(q * double(v.size())))];
}

}  // namespace

void runDockingMission(const NavigationBenchOptions& options, nlohmann::json& out) {
  const int starts = options.starts > 0 ? options.starts : 20;
  app::MissionDemoOptions o;
  o.session.world = options.worldFile;
  o.missionTimeLimit = 400.0;
  const auto taught = app::teachMissionDemo(o, options.workDir / "docking-mission.db");
  nlohmann::json runs = nlohmann::json::array();
  std::vector<double> lateral, cycle, tasks;
  int success = 0;
  std::uint64_t collisions = 0;
  for (int i = 0; i < starts; ++i) {
    o.session.seed = options.seed * 1000 + std::uint64_t(i);
    const auto r = app::runMissionDemo(o, taught);
    const double lat = r.at("final_lateral_error_m").get<double>();
    const double head = r.at("final_heading_error_deg").get<double>();
    const auto col = r.at("collisions").get<std::uint64_t>();
    const bool ok = r.at("outcome") == "arrived" && lat <= 0.02 && head <= 2.0 && col == 0;
    success += ok ? 1 : 0;
    collisions += col;
    lateral.push_back(lat);
    cycle.push_back(r.at("cycle_ms_p95").get<double>());
    tasks.push_back(r.at("task_ms_p95").get<double>());
    std::cerr << "docking_mission: start " << i + 1 << " of " << starts << ": "
              << r.at("outcome").get<std::string>() << ", " << lat << " m, " << head << " deg ("
              << r.at("reason").get<std::string>() << ")\n";
    runs.push_back({{"seed", o.session.seed},
                    {"start_offset", r.at("start_offset")},
                    {"outcome", r.at("outcome")},
                    {"reason", r.at("reason")},
                    {"edges_done", r.at("edges_done")},
                    {"duration_s", r.at("duration_s")},
                    {"final_lateral_error_m", lat},
                    {"final_heading_error_deg", head},
                    {"collisions", col},
                    {"cycle_ms_p95", r.at("cycle_ms_p95")},
                    {"task_ms_p95", r.at("task_ms_p95")},
                    {"wall_time_s", r.at("wall_time_s")}});
  }
  out["docking_success"] = success;
  out["docking_lateral_error_m"] = quantile(lateral, 0.5);
  // p95 of the engine's work per cycle, the worst run's: the scheduled tasks (perception,
  // localization, behaviours, mission), without the simulator's rendering in the device reads
  // and without the lock-step waits for localization's background job (a robot's wall-clock
  // engine has neither). With them: cycle_ms_with_devices.
  const auto worst = [](const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
  };
  out["cycle_ms"] = worst(tasks);
  out["cycle_ms_with_devices"] = worst(cycle);
  out["docking_mission"] = {
      {"starts", starts},
      {"success", success},
      {"collisions", collisions},
      {"lateral_error_median_m", quantile(lateral, 0.5)},
      {"cycle_ms_p95_max", worst(cycle)},
      // the same without the device reads (the simulator's rendering) and lock-step waits
      {"task_ms_p95_max", worst(tasks)},
      {"teach_wall_time_s", taught.wallSeconds},
      {"runs", runs}};
}

std::vector<std::string> checkDockingMission(const nlohmann::json& out) {
  std::vector<std::string> failed;
  const auto& p = out.at("docking_mission");
  const int starts = p.at("starts").get<int>();
  const int need = starts - starts / 20;
  if (out.at("docking_success").get<int>() < need)
    failed.push_back(std::to_string(out.at("docking_success").get<int>()) + " of " +
                     std::to_string(starts) +
                     " missions arrived within 2 cm and 2 deg without collision (need " +
                     std::to_string(need) + ")");
  if (out.at("docking_lateral_error_m").get<double>() > 0.02)
    failed.push_back("median final lateral error above 2 cm");
  if (p.at("collisions").get<std::uint64_t>() != 0) failed.push_back("collisions");
  if (out.at("cycle_ms").get<double>() > 33.0) failed.push_back("cycle_ms above 33 ms");
  return failed;
}

}  // namespace visnav::bench
