#include "commands.h"

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app_paths.h"
#include "demo.h"

namespace visnav::cli {

int demoCommand(const std::vector<std::string>& args, const std::atomic<bool>& interrupted) {
  const CliArgs a(args, {"drive-script", "world", "seed", "json", "database", "snapshot"},
                  {"realtime", "no-render"});
  app::DemoOptions o;
  if (auto v = a.value("drive-script")) o.driveScript = *v;
  if (auto v = a.value("world")) o.session.world = *v;
  if (auto v = a.value("database")) o.database = *v;
  if (auto v = a.value("snapshot")) o.snapshotDir = *v;
  o.session.seed = a.unsignedValue("seed", 1);
  o.session.realtime = a.flag("realtime");
  o.session.render = !a.flag("no-render");
  o.interrupted = &interrupted;
  const auto result = app::runDemo(o);
  std::cout << app::demoSummary(result);
  if (auto out = a.value("json")) writeJson(*out, result);
  return result["stop_reason"].get<std::string>().empty() ? 0 : 3;
}

void writeText(const std::string& file, const std::string& text) {
  const std::string tmp = file + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error(file + ": cannot be written");
    f << text;
    if (!f.flush()) throw std::runtime_error(file + ": write failed");
  }
  std::filesystem::rename(tmp, file);  // never a half-written result
}

void writeJson(const std::string& file, const nlohmann::json& j) {
  writeText(file, j.dump(2) + "\n");
}

}  // namespace visnav::cli
