#pragma once
// `visnav-cli bench navigation [--parts LIST] [--seed S] [--starts N] --json OUT [--check]`:
// the measured acceptance of visual navigation and missions (issue "Visual navigation and
// missions", docs/benchmarks.md). Each part lives in its own file (navigation_bench_<part>.cpp)
// and is listed in navigationBenchParts(); a part writes its figures into the shared JSON and
// says which of them miss their target.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace visnav::bench {

struct NavigationBenchOptions {
  std::uint64_t seed = 1;
  int starts = 0;  ///< runs per experiment; 0 = the part's own default (e.g. 20 docking starts)
  std::filesystem::path worldFile;   ///< resources/worlds/default.json
  std::filesystem::path textureDir;  ///< resources/textures
  std::filesystem::path workDir;     ///< scratch folder for databases (removed afterwards)
};

struct NavigationBenchPart {
  std::string name;  ///< --parts key
  /// Runs the experiment and writes its figures into `out`.
  std::function<void(const NavigationBenchOptions&, nlohmann::json& out)> run;
  /// The failed checks of the figures this part wrote (empty when all pass).
  std::function<std::vector<std::string>(const nlohmann::json& out)> check;
};

/// Every part, in the order they run.
const std::vector<NavigationBenchPart>& navigationBenchParts();

/// Runs the named parts (all when `parts` is empty); throws std::invalid_argument for an
/// unknown part name, listing the known ones. Adds "checks" (the failed checks) to the result.
nlohmann::json runNavigationBench(const NavigationBenchOptions& options,
                                  const std::vector<std::string>& parts,
                                  std::vector<std::string>& failed);

}  // namespace visnav::bench
