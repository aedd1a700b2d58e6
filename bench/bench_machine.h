#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

namespace visnav::bench {

/// "<cpu model>, <n> cores, <memory>" read from /proc.
std::string machineDescription();
/// What every benchmark's JSON carries to pin its conditions: machine, date, commit, build.
void addProvenance(nlohmann::json& out);

}  // namespace visnav::bench
