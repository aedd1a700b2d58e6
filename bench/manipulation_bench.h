#pragma once
// Part "mobile_manipulation" of `visnav-cli bench viewgraph` (issue 8 item 7, docs/
// mobile-manipulation.md): the docking route and the workcell's products are taught once, then
// the docking mission runs from N seeded starts (the docking bench's first N) and, once docked,
// the arm aligns its gripper with the cereal box. A run counts when the mission arrives and the
// alignment ends within 1 mm and 0.2 deg of the pre-grasp view (SimulatorOracle). Each run also
// reports what replaying the taught pre-grasp joints would have left (the negative control).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace visnav::bench {

struct ManipulationBenchOptions {
  std::uint64_t seed = 1;
  int starts = 10;
  std::filesystem::path workDir;  ///< the taught database goes here (empty: a temporary one)
  std::function<void(const std::string&, int, int)> progress;
};

nlohmann::json runMobileManipulationBench(const ManipulationBenchOptions& options);
/// >= 9 of 10 (N - N/10) aligned within 1 mm / 0.2 deg after arriving.
std::vector<std::string> checkMobileManipulation(const nlohmann::json& part);

}  // namespace visnav::bench
