#pragma once
// Bench part "docking_mission" of `visnav-cli bench navigation` (issue 7 "Docking mission"): the
// docking route of `visnav-cli mission --demo docking` is taught once, then the mission runs
// from N seeded starts near the first waypoint (+-0.5 m lateral, +-15 deg heading; default 20)
// with the behaviours of core/navigation (app/common/mission_behaviours.h). A start counts when
// the mission arrives with final lateral error <= 2 cm, heading error <= 2 deg (SimulatorOracle
// against the pose the goal was taught at) and no collision. Writes docking_success (of N),
// docking_lateral_error_m (median over the starts), cycle_ms (p95 of the engine's scheduled work
// per cycle during the missions: no rendering, no lock-step waits; the worst run's) and a
// "docking_mission" object with every run.

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "navigation_bench.h"

namespace visnav::bench {

void runDockingMission(const NavigationBenchOptions& options, nlohmann::json& out);
/// --check: >= 19 of 20 (N - N/20), median lateral <= 2 cm, 0 collisions, cycle <= 33 ms.
std::vector<std::string> checkDockingMission(const nlohmann::json& out);

}  // namespace visnav::bench
