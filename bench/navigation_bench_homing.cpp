#include "navigation_bench_homing.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>

#include "bench_statistics.h"
#include "homing_episode.h"

namespace visnav::bench {

namespace {

constexpr double kResidualLimit = 0.05;  // m, issue 7 (thesis: about 5 cm)

double maxOf(const std::vector<double>& v) {
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

}  // namespace

void runHomingBench(const NavigationBenchOptions& o, nlohmann::json& out) {
  const int starts = o.starts > 0 ? o.starts : 20;
  auto& residual = out["homing_residual_m"];
  // The same starts (seed, side, heading) for (a), (b) and (c).
  for (auto controller :
       {navigation::HomingController::Jacobian, navigation::HomingController::Moments,
        navigation::HomingController::Polar}) {
    auto& entry = residual[std::string(navigation::homingControllerName(controller))];
    for (int scene : {0, 1, 2}) {  // poster (vertical plane), ceiling (horizontal), corridor
      const bool ceiling = scene == 1, corridor = scene == 2;
      if (corridor && controller == navigation::HomingController::Jacobian) continue;
      if (ceiling && controller == navigation::HomingController::Jacobian) {
        entry["horizontal_plane"] = {
            {"applicable", false},
            {"why", "controller (a)'s Jacobian is written for the vertical virtual plane"}};
        continue;
      }
      std::vector<double> lat, lon, head, time;
      int arrived = 0;
      for (int i = 0; i < starts; ++i) {
        HomingEpisodeSpec s;
        s.controller = controller;
        s.ceiling = ceiling;
        s.corridor = corridor;
        s.seed = o.seed + std::uint64_t(i);
        std::mt19937_64 rng(s.seed * 1000003ULL);
        std::uniform_real_distribution<double> heading(-5.0, 5.0);
        s.lateral = (i % 2 ? -0.5 : 0.5) * (corridor ? 0.6 : 1.0);  // corridor: +-0.3 m
        s.longitudinal = -3.0;
        s.heading = heading(rng) * M_PI / 180.0;
        const auto r = runHomingEpisode(s);
        arrived += r.done ? 1 : 0;
        lat.push_back(r.lateralError);
        lon.push_back(r.longitudinalError);
        head.push_back(r.headingErrorDeg);
        time.push_back(r.time);
      }
      nlohmann::json j = {{"median_lateral", median(lat)},
                          {"max_lateral", maxOf(lat)},
                          {"median_longitudinal", median(lon)},
                          {"max_longitudinal", maxOf(lon)},
                          {"median_heading_deg", median(head)},
                          {"max_heading_deg", maxOf(head)},
                          {"median_time_s", median(time)},
                          {"arrived", arrived},
                          {"starts", starts}};
      if (corridor) {
        // Reported, not checked: the 5 cm target is for the poster (fig. 4.9).
        j["setup"] =
            "corridor 2 m wide, features on both side walls and the end wall 8 m ahead, start "
            "+-0.3 m lateral, 3 m behind; 0.3 px noise, 10 Hz";
        entry["corridor"] = j;
      } else if (!ceiling) {
        j["setup"] = "vertical plane: poster 1.3 m ahead of the goal, 0.3 px noise, 10 Hz";
        if (controller == navigation::HomingController::Jacobian)
          j["template"] =
              "4 well-spread matched poster features (nearest the corners of the matched set), "
              "assumed on a plane 1.5 m ahead of the reference view";
        entry.update(j);
      } else {
        j["setup"] = "ceiling texture 1.5 m above the camera, 0.3 px noise, 10 Hz";
        entry["horizontal_plane"] = j;
      }
    }
  }
}

std::vector<std::string> checkHomingBench(const nlohmann::json& out) {
  std::vector<std::string> failed;
  if (!out.contains("homing_residual_m")) return {"homing_residual_m missing"};
  std::vector<std::pair<std::string, nlohmann::json>> entries;
  const auto& all = out.at("homing_residual_m");
  for (const char* c : {"jacobian", "moments", "polar"})
    if (!all.contains(c)) failed.push_back(std::string("homing_residual_m: no entry for ") + c);
  for (const auto& [name, r] : all.items()) {
    // The 5 cm target is for (b) and (c) (issue 7); (a) is reported for the comparison.
    if (name == "jacobian") continue;
    entries.emplace_back(name, r);
    if (r.contains("horizontal_plane"))
      entries.emplace_back(name + " (horizontal plane)", r.at("horizontal_plane"));
  }
  for (const auto& [name, r] : entries) {
    if (r.value("arrived", 0) < r.value("starts", 0))
      failed.push_back(name + ": " + std::to_string(r.value("arrived", 0)) + " of " +
                       std::to_string(r.value("starts", 0)) + " runs arrived");
    for (const char* key : {"max_lateral", "max_longitudinal"})
      if (r.value(key, 1e9) > kResidualLimit)
        failed.push_back(name + ": " + key + " " + std::to_string(r.value(key, 1e9)) +
                         " m > 0.05 m");
  }
  return failed;
}

}  // namespace visnav::bench
