#pragma once
// `visnav-cli bench servo`: the shipped scenarios (resources/scenarios) with every controller,
// and the two 100-start robustness sets of issue 5 (every reference feature in view; 40-70 % in
// view) with the moments controller, on the projected-feature camera.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace visnav::bench {

struct ServoBenchOptions {
  std::filesystem::path scenarioDir;  ///< resources/scenarios
  int starts = 100;                   ///< per robustness set
  std::uint64_t seed = 1;
  /// resources/textures: rendered-image timing with ORB and SIFT (empty: skipped)
  std::filesystem::path textureDir;
  int renderedIterations = 60;
};

/// {"runs": [...], "random_success_rate", "partial_view_success_rate", "robustness": {...}}
nlohmann::json runServoBench(const ServoBenchOptions& options);
/// The targets; returns the failed checks and adds "checks" to out.
std::vector<std::string> checkServoBench(nlohmann::json& out);

}  // namespace visnav::bench
