#include "manipulation_bench.h"

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "bench_statistics.h"
#include "mission_demo.h"
#include "object_alignment.h"

namespace visnav::bench {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

nlohmann::json runMobileManipulationBench(const ManipulationBenchOptions& options) {
  const bool ownDir = options.workDir.empty();
  const auto dir = ownDir ? std::filesystem::temp_directory_path() /
                                ("visnav-manipulation-" + std::to_string(::getpid()))
                          : options.workDir;
  std::filesystem::create_directories(dir);
  app::MissionDemoOptions o;
  o.missionTimeLimit = 400.0;
  o.alignObject = "cereal box";
  if (options.progress) options.progress("mobile manipulation: teaching", 0, 1);
  const auto taught = app::teachMissionDemo(o, dir / "manipulation.db");
  nlohmann::json runs = nlohmann::json::array();
  std::vector<double> errorsMm, errorsDeg, replayMm, iterations;
  int arrived = 0, aligned = 0;
  for (int i = 0; i < options.starts; ++i) {
    if (options.progress) options.progress("mobile manipulation: runs", i, options.starts);
    o.session.seed = options.seed * 1000 + std::uint64_t(i);
    const auto r = app::runMissionDemo(o, taught);
    const auto& a = r.at("alignment");
    nlohmann::json row = {{"seed", o.session.seed},
                          {"outcome", r.at("outcome")},
                          {"reason", r.at("reason")},
                          {"final_lateral_error_m", r.at("final_lateral_error_m")},
                          {"final_heading_error_deg", r.at("final_heading_error_deg")},
                          {"alignment", a}};
    if (a.is_object()) {
      ++arrived;
      const auto& d = a.at("docked_offset");
      const geometry::RobotPose docked{d.at("lateral_m").get<double>(),
                                       d.at("forward_m").get<double>(),
                                       d.at("heading_deg").get<double>() * kDeg};
      const auto replay = preGraspJointReplay(docked);
      row["joint_replay_error_mm"] = 1000.0 * replay.translationNorm();
      row["joint_replay_error_deg"] = replay.angle() / kDeg;
      replayMm.push_back(1000.0 * replay.translationNorm());
      if (a.at("final_error_mm").is_number()) {
        const double mm = a.at("final_error_mm").get<double>();
        const double deg = a.at("final_error_deg").get<double>();
        errorsMm.push_back(mm);
        errorsDeg.push_back(deg);
        if (a.at("outcome") == "aligned" && mm <= 1.0 && deg <= 0.2) {
          ++aligned;
          iterations.push_back(a.at("iterations").get<double>());
        }
      }
    }
    runs.push_back(std::move(row));
  }
  if (ownDir) std::filesystem::remove_all(dir);
  const auto worst = [](const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
  };
  return {{"object", "cereal box"},
          {"arm", "katana5"},
          {"strategy", "orvs"},
          {"starts", options.starts},
          {"arrived", arrived},
          {"aligned", aligned},
          {"final_error_mm_median", median(errorsMm)},
          {"final_error_mm_max", worst(errorsMm)},
          {"final_error_deg_max", worst(errorsDeg)},
          {"iterations_median", median(iterations)},
          {"joint_replay_error_mm_median", median(replayMm)},
          {"teach_wall_time_s", taught.wallSeconds},
          {"runs", runs}};
}

std::vector<std::string> checkMobileManipulation(const nlohmann::json& p) {
  std::vector<std::string> failed;
  const int starts = p.at("starts").get<int>();
  const int need = starts - starts / 10;
  if (p.at("aligned").get<int>() < need)
    failed.push_back("mobile manipulation: " + std::to_string(p.at("aligned").get<int>()) + " of " +
                     std::to_string(starts) +
                     " runs docked and aligned within 1 mm and 0.2 deg (need " +
                     std::to_string(need) + ")");
  return failed;
}

}  // namespace visnav::bench
