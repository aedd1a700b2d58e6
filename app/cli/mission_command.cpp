#include <iostream>
#include <nlohmann/json.hpp>

#include "app_paths.h"
#include "commands.h"
#include "mission_demo.h"

namespace visnav::cli {

int missionCommand(const std::vector<std::string>& args, const std::atomic<bool>& interrupted) {
  const CliArgs a(args, {"world", "demo", "seed", "json", "database", "time-limit"}, {});
  app::MissionDemoOptions o;
  const auto world = a.value("world").value_or("office");
  // "office" names the default world; anything else is a world file.
  if (world != "office") o.session.world = world;
  o.demo = a.value("demo").value_or("docking");
  if (o.demo != "docking")
    throw UsageError("mission: --demo " + o.demo + ": unknown demo (known: docking)");
  if (auto v = a.value("database")) o.database = *v;
  o.session.seed = a.unsignedValue("seed", 1);
  o.missionTimeLimit = static_cast<double>(a.unsignedValue("time-limit", 600));
  o.interrupted = &interrupted;
  const auto result = app::runMissionDemo(o);
  std::cout << app::missionDemoSummary(result);
  if (auto out = a.value("json")) writeJson(*out, result);
  const auto outcome = result["outcome"].get<std::string>();
  return outcome == "arrived" ? 0 : 3;
}

}  // namespace visnav::cli
