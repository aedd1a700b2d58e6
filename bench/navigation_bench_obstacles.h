#pragma once
// Part "obstacles" of `visnav-cli bench navigation` (issue 7 "Obstacles", fig. 3.7): the pillar
// ahead-left and ahead-right of bench/reactive_scenes.h, `starts` seeded runs each (default 10),
// with turn around > obstacle avoidance > constant velocity: collisions (SimulatorOracle), the
// least clearance between the robot and any solid; and the textureless wall ahead: how often the
// turn-around layer takes over and turns the robot back without a collision. JSON under
// "obstacles": pillar_left / pillar_right {runs, collision_free, collisions, min_clearance_m,
// clearance_m[]}, textureless_wall {runs, turn_around, turn_around_rate, collisions}.
// --check: 10/10 per side without collision, turn-around in at least 9 of 10 runs.

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "navigation_bench.h"

namespace visnav::bench {

void runObstaclesPart(const NavigationBenchOptions& options, nlohmann::json& out);
std::vector<std::string> checkObstaclesPart(const nlohmann::json& out);

}  // namespace visnav::bench
