#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app_paths.h"
#include "commands.h"
#include "mission_demo.h"
#include "object_alignment.h"

namespace visnav::cli {

int missionCommand(const std::vector<std::string>& args, const std::atomic<bool>& interrupted) {
  const CliArgs a(args,
                  {"world", "demo", "seed", "json", "database", "time-limit", "from", "to",
                   "without", "homing", "engage-matches", "engage-percent", "align", "on-table"},
                  {"no-behaviours", "trace"});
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
  if (auto v = a.value("from")) o.from = *v;
  if (auto v = a.value("to")) o.to = *v;
  if (auto v = a.value("without")) {  // comma-separated behaviour names
    std::stringstream list(*v);
    for (std::string name; std::getline(list, name, ',');)
      if (!name.empty()) o.leaveOut.insert(name);
  }
  if (auto v = a.value("homing")) {
    if (*v == "moments")
      o.homingController = navigation::HomingController::Moments;
    else if (*v == "polar")
      o.homingController = navigation::HomingController::Polar;
    else
      throw UsageError("mission: --homing " + *v + ": unknown controller (moments, polar)");
  }
  if (a.value("engage-matches"))
    o.engageMatches = static_cast<int>(a.unsignedValue("engage-matches", 15));
  if (a.value("engage-percent"))
    o.engageFraction = static_cast<double>(a.unsignedValue("engage-percent", 25)) / 100.0;
  // Mobile manipulation: the demo teaches the workcell's products; refuse others before the
  // route is taught.
  const auto product = [](const std::string& option, const std::string& name, bool orNone) {
    std::string known;
    for (const char* k : bench::kWorkcellObjects) {
      if (name == k) return name;
      known += (known.empty() ? "'" : ", '") + std::string(k) + "'";
    }
    if (orNone && name == "none") return name;
    throw UsageError("mission: --" + option + " '" + name + "': unknown object (known: " + known +
                     (orNone ? ", or 'none'" : "") + ")");
  };
  if (auto v = a.value("align")) o.alignObject = product("align", *v, false);
  if (auto v = a.value("on-table")) {
    if (o.alignObject.empty()) throw UsageError("mission: --on-table needs --align OBJECT");
    o.onTable = product("on-table", *v, true);
  }
  o.navigationBehaviours = !a.flag("no-behaviours");
  o.traceLayers = a.flag("trace");
  o.interrupted = &interrupted;
  const auto result = app::runMissionDemo(o);
  std::cout << app::missionDemoSummary(result);
  if (auto out = a.value("json")) writeJson(*out, result);
  const auto outcome = result["outcome"].get<std::string>();
  return outcome == "arrived" ? 0 : 3;
}

}  // namespace visnav::cli
