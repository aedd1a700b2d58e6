#pragma once
// The mission rows of `visnav-cli bench faults` (docs/safety.md): faults injected into a running
// mission (the mission task of app/common on a wall-clock engine with the fault devices).

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace visnav::bench {

/// Names of the mission faults, in bench order.
std::vector<std::string> missionFaultNames();
/// The row of mission fault `name` (fields fault, injections, stop_ms, outcome, ok, ...).
nlohmann::json measureMissionFault(const std::string& name, int injections);

}  // namespace visnav::bench
