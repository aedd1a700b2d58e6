#pragma once
// Bench part "doors" of `visnav-cli bench navigation`: door detection on the labelled rendered
// set (bench/door_dataset.h): door_fp_rate, door_fn_rate, per camera, per layout, held out.

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "navigation_bench.h"

namespace visnav::bench {

/// Layouts of the set: the default world, three generated tuning layouts and two held out.
struct DoorLayout;
std::vector<DoorLayout> doorBenchLayouts(const NavigationBenchOptions& options);
void runDoorsPart(const NavigationBenchOptions& options, nlohmann::json& out);
std::vector<std::string> checkDoorsPart(const nlohmann::json& out);

}  // namespace visnav::bench
