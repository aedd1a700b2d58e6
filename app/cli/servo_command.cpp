// `visnav-cli servo --scenario FILE [--controller moments|ibvs|virtual-plane]
//  [--ibvs-depth desired|current|mean] [--json OUT] [--no-trace]`: one closed-loop servo run of a
// documented scenario (docs/servo-scenarios.md) on the projected-feature camera.

#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "servo_bench_scenario.h"

namespace visnav::cli {

int servoCommand(const std::vector<std::string>& args) {
  const CliArgs a(args, {"scenario", "controller", "ibvs-depth", "json"}, {"no-trace"});
  const auto file = a.value("scenario");
  if (!file) throw UsageError("servo: --scenario FILE is required");
  auto s = bench::loadServoScenario(*file);
  if (auto c = a.value("controller")) {
    if (*c != "moments" && *c != "ibvs" && *c != "virtual-plane")
      throw UsageError("servo: --controller must be moments, ibvs or virtual-plane, not '" + *c +
                       "'");
    s.controller = *c;
  }
  if (auto d = a.value("ibvs-depth")) {
    if (*d != "desired" && *d != "current" && *d != "mean")
      throw UsageError("servo: --ibvs-depth must be desired, current or mean, not '" + *d + "'");
    s.ibvsDepth = *d;
  }
  const auto run = bench::runServoScenario(s);
  const auto& r = run.result;
  std::cout << "servo " << run.scenario << " with " << run.controller << ": "
            << (r.converged ? "converged at iteration " + std::to_string(r.iterations)
                            : "NOT converged")
            << ", " << r.iterationsRun << " iterations run, residual " << r.residualMm << " mm "
            << r.residualDeg << " deg, distance growth " << 100.0 * r.maxDistanceGrowth << " %, "
            << run.msPerIteration << " ms/iteration\n";
  if (!r.failure.empty()) std::cout << "  " << r.failure << "\n";
  if (auto out = a.value("json")) {
    auto j = bench::servoRunJson(run, !a.flag("no-trace"));
    j["scenario_file"] = *file;
    writeJson(*out, j);
  }
  return r.converged ? 0 : 3;
}

}  // namespace visnav::cli
