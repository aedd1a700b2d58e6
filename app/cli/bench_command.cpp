#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "engine_bench.h"

namespace visnav::cli {

int benchCommand(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError("bench: name a suite (engine)");
  const std::string suite = args[0];
  const CliArgs a({args.begin() + 1, args.end()}, {"json", "cycles", "seed"}, {"check"});
  nlohmann::json out;
  std::vector<std::string> failed;
  if (suite == "engine") {
    bench::EngineBenchOptions o;
    o.cycles = static_cast<int>(a.unsignedValue("cycles", 300));
    o.seed = a.unsignedValue("seed", 1);
    out = bench::runEngineBench(o);
    failed = bench::checkEngineBench(out);
  } else {
    throw UsageError("bench: unknown suite '" + suite + "' (known: engine)");
  }
  std::cout << out.dump(2) << "\n";
  if (auto f = a.value("json")) writeJson(*f, out);
  if (a.flag("check") && !failed.empty()) {
    for (const auto& f : failed) std::cerr << "bench " << suite << ": below target: " << f << "\n";
    return 4;
  }
  return 0;
}

}  // namespace visnav::cli
