#pragma once
// `visnav-cli bench engine`: render cost of both simulated cameras running together and the
// engine cycle, in lock-step on the default world along the default drive script.

#include <nlohmann/json_fwd.hpp>

namespace visnav::bench {

struct EngineBenchOptions {
  int cycles = 300;  ///< 10 s of simulated time at 30 Hz
  std::uint64_t seed = 1;
};

/// Runs the benchmark; the JSON has perspective_ms, omni_ms, cycle_ms (medians), machine, ...
nlohmann::json runEngineBench(const EngineBenchOptions& options);
/// The targets; returns the failed checks (empty = all pass) and adds "checks" to out.
std::vector<std::string> checkEngineBench(nlohmann::json& out);

}  // namespace visnav::bench
