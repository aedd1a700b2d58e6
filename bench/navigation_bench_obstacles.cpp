#include "navigation_bench_obstacles.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>

#include "reactive_scenes.h"

namespace visnav::bench {

namespace {

nlohmann::json pillarRuns(const ReactivePaths& paths, bool left, std::uint64_t firstSeed,
                          int runs) {
  int free = 0;
  std::uint64_t collisions = 0;
  double minClearance = 1e9;
  std::vector<double> clearances;
  for (int i = 0; i < runs; ++i) {
    const auto r = runReactive(pillarScenario(paths, left, firstSeed + std::uint64_t(i)));
    const bool ok = !r.collided && !r.odometryCollision && r.z > pillarPlace(left).z + 0.5;
    free += ok;
    collisions += r.collided ? std::max<std::uint64_t>(1, r.collisions) : 0;
    minClearance = std::min(minClearance, r.minClearance);
    clearances.push_back(std::round(r.minClearance * 1000) / 1000);
    std::cerr << "obstacles: pillar " << (left ? "left" : "right") << " seed "
              << firstSeed + std::uint64_t(i) << (ok ? " passed" : " FAILED") << ", clearance "
              << r.minClearance << " m\n";
  }
  return {{"runs", runs},
          {"collision_free", free},
          {"collisions", collisions},
          {"min_clearance_m", minClearance},
          {"clearance_m", clearances},
          {"first_seed", firstSeed}};
}

}  // namespace

void runObstaclesPart(const NavigationBenchOptions& o, nlohmann::json& out) {
  cv::setNumThreads(2);
  const int runs = o.starts > 0 ? o.starts : 10;
  const ReactivePaths paths{o.worldFile, o.textureDir, o.workDir / "obstacles"};
  auto& part = out["obstacles"];
  part["layers"] = "turn around > obstacle avoidance > constant velocity";
  part["pillar_left"] = pillarRuns(paths, true, o.seed, runs);
  part["pillar_right"] = pillarRuns(paths, false, o.seed + 100, runs);
  int turned = 0;
  std::uint64_t collisions = 0;
  for (int i = 0; i < runs; ++i) {
    const auto seed = o.seed + std::uint64_t(i);
    const auto r = runReactive(texturelessWallScenario(paths, seed));
    const bool ok = r.firstWin("turn around") >= 0 && std::abs(r.theta) >= 2.6 && !r.collided;
    turned += ok;
    collisions += r.collided;
    std::cerr << "obstacles: textureless wall seed " << seed << (ok ? " turned" : " FAILED")
              << "\n";
  }
  part["textureless_wall"] = {{"runs", runs},
                              {"turn_around", turned},
                              {"turn_around_rate", double(turned) / runs},
                              {"collisions", collisions}};
}

std::vector<std::string> checkObstaclesPart(const nlohmann::json& out) {
  std::vector<std::string> failed;
  const auto& p = out.at("obstacles");
  for (const char* side : {"pillar_left", "pillar_right"}) {
    const int runs = p.at(side).at("runs"), free = p.at(side).at("collision_free");
    if (runs < 10 || free != runs)
      failed.push_back(std::string(side) + ": " + std::to_string(free) + "/" +
                       std::to_string(runs) + " without collision (target 10/10)");
  }
  const int runs = p.at("textureless_wall").at("runs"),
            turned = p.at("textureless_wall").at("turn_around");
  if (10 * turned < 9 * runs)
    failed.push_back("textureless_wall: turn-around in " + std::to_string(turned) + "/" +
                     std::to_string(runs) + " (target >= 90 %)");
  return failed;
}

}  // namespace visnav::bench
