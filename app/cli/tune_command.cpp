// `visnav-cli tune --scenario FILE [--json OUT] [--resume STATE] [--budget N] [--seed S]
//  [--plain] [--sigma X]`: gain tuning of the moments controller (thesis sec. 5.3.1) by
// model-assisted CMA-ES (--plain: without pre-selection) on the projected-feature camera, cost of
// eq. 5.24 over the scenario's tuning starts (docs/servo-scenarios.md "tuning", docs/cli.md).
// The state is written atomically after every generation; --resume continues from it.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.h"
#include "tune_problem.h"

namespace visnav::cli {

namespace {

constexpr const char* kStateFormat = "visnav-tune-state 1";

void progress(long done, long budget, const bench::TuningGeneration& g) {
  constexpr int kWidth = 30;
  const int filled = int(std::min<long>(kWidth, kWidth * done / std::max<long>(1, budget)));
  std::cerr << "\r[" << std::string(std::size_t(filled), '#')
            << std::string(std::size_t(kWidth - filled), '.') << "] " << done << "/" << budget
            << " evaluations, generation " << g.generation << ", best " << g.best << ", sigma "
            << g.sigma << "   " << std::flush;
}

nlohmann::json readState(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot be read");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    throw std::runtime_error(file + ": not a tuning state (invalid JSON: " + e.what() + ")");
  }
  if (!j.is_object() || j.value("format", "") != kStateFormat)
    throw std::runtime_error(file + ": field 'format': expected '" + kStateFormat + "'");
  return j;
}

}  // namespace

int tuneCommand(const std::vector<std::string>& args) {
  const CliArgs a(args, {"scenario", "json", "resume", "budget", "seed", "sigma"}, {"plain"});
  const auto file = a.value("scenario");
  if (!file) throw UsageError("tune: --scenario FILE is required");
  const auto scenario = bench::loadServoScenario(*file);
  const bench::ServoTuningProblem problem(scenario);
  long budget = long(a.unsignedValue("budget", 300));
  if (budget < 1) throw UsageError("tune: --budget must be at least 1");
  const auto stateFile =
      a.value("resume").value_or(a.value("json") ? *a.value("json") + ".state" : std::string());
  std::vector<bench::TuningGeneration> history;
  std::optional<tuning::CmaEs> es;
  double initialCost = 0.0;
  const servo::MomentGains initial = scenario.gains;
  if (a.value("resume") && std::filesystem::exists(*a.value("resume"))) {
    const auto st = readState(*a.value("resume"));
    if (st.value("scenario", "") != scenario.name)
      throw std::runtime_error(*a.value("resume") + ": field 'scenario': the state is of '" +
                               st.value("scenario", "") + "', not '" + scenario.name + "'");
    es = tuning::CmaEs::fromText(st.at("cma_es").get<std::string>());
    if (es->dimension() != problem.dimension())
      throw std::runtime_error(*a.value("resume") + ": field 'cma_es': dimension " +
                               std::to_string(es->dimension()) + ", the scenario tunes " +
                               std::to_string(problem.dimension()));
    history = bench::historyFromJson(st.at("history"));
    initialCost = st.at("initial_cost").get<double>();
    if (!a.value("budget")) budget = st.value("budget", budget);
    std::cerr << "tune: resuming " << scenario.name << " at generation " << es->generation() << " ("
              << es->evaluations() << " evaluations)\n";
  } else {
    tuning::CmaEsSettings cs;
    cs.seed = a.unsignedValue("seed", 1);
    cs.preselection = !a.flag("plain");
    if (auto s = a.value("sigma")) {
      try {
        cs.sigma0 = std::stod(*s);
      } catch (const std::exception&) {
        throw UsageError("tune: --sigma expects a number, not '" + *s + "'");
      }
      if (!(cs.sigma0 > 0)) throw UsageError("tune: --sigma must be positive");
    }
    es.emplace(problem.encode(initial), cs);
    initialCost = problem.cost(initial, scenario.tuning.starts);
    std::cerr << "tune: " << scenario.name << ", " << problem.dimension()
              << " parameters, cost of the scenario's gains (eq. 5.24) " << initialCost << "\n";
  }
  const auto stateJson = [&](const tuning::CmaEs& e) {
    return nlohmann::json{{"format", kStateFormat},
                          {"scenario", scenario.name},
                          {"scenario_file", *file},
                          {"budget", budget},
                          {"initial_cost", initialCost},
                          {"cma_es", e.toText()},
                          {"history", bench::historyJson(history)}};
  };
  bench::runTuning(problem, *es, budget, history,
                   [&](const tuning::CmaEs& e, const bench::TuningGeneration& g) {
                     if (!stateFile.empty()) writeJson(stateFile, stateJson(e));
                     progress(e.evaluations(), budget, g);
                     return true;
                   });
  std::cerr << "\n";
  const auto best = problem.decode(es->best());
  const double bestCost = es->bestCost();
  nlohmann::json out{
      {"scenario", scenario.name},
      {"scenario_file", *file},
      {"optimiser", es->settings().preselection ? "model-assisted CMA-ES" : "CMA-ES"},
      {"seed", es->settings().seed},
      {"budget", budget},
      {"evaluations", es->evaluations()},
      {"generations", es->generation()},
      {"cost", "eq. 5.24, mean over the tuning starts"},
      {"tuning_starts", scenario.tuning.starts.size()},
      {"horizon_s", scenario.tuning.horizon},
      {"quadrature", scenario.tuning.piecewiseLinear ? "piecewise_linear" : "left_rectangle"},
      {"initial_gains", bench::gainsJson(initial)},
      {"initial_cost", initialCost},
      {"best_gains", bench::gainsJson(best)},
      {"best_cost", bestCost},
      {"cost_ratio", bestCost > 0 ? initialCost / bestCost : 0.0},
      {"history", bench::historyJson(history)}};
  std::cout << "tune " << scenario.name << ": cost " << initialCost << " -> " << bestCost << " ("
            << (bestCost > 0 ? initialCost / bestCost : 0.0) << "x) in " << es->evaluations()
            << " evaluations; kp";
  for (double k : best.kp) std::cout << " " << k;
  std::cout << ", kd";
  for (double k : best.kd) std::cout << " " << k;
  std::cout << "\n";
  if (auto o = a.value("json")) writeJson(*o, out);
  return 0;
}

}  // namespace visnav::cli
