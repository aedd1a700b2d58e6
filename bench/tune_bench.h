#pragma once
// `visnav-cli bench tune`: the gain-tuning acceptance of issue 5 on resources/scenarios/
// tune-6dof.json: the frozen hand-tuned defaults vs the tuned gains on the four tuning starts and
// on the held-out starts (eq. 5.24), and plain vs model-assisted CMA-ES (real evaluations until
// plain CMA-ES's best cost is reached), over seeds.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace visnav::bench {

struct TuneBenchOptions {
  std::filesystem::path scenario;  ///< resources/scenarios/tune-6dof.json
  long budget = 300;               ///< real evaluations per optimiser run
  std::vector<std::uint64_t> seeds{1, 2};
};

nlohmann::json runTuneBench(const TuneBenchOptions& options);
/// >= 2x cost cut on the tuning starts, held-out not worse, >= 15 % fewer evaluations.
std::vector<std::string> checkTuneBench(nlohmann::json& out);

}  // namespace visnav::bench
