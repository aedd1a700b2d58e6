// `visnav-cli viewgraph train [--scene globe|cylinder|cuboid] [--runs N] [--seed S] [--held-out F]
// [--out MODEL]
//  [--json OUT]`: record servo runs on the scene's reference views, train the cost model with
// and without the control criteria on the same split by run, print tables 6.1 and 6.2 and store
// the model (docs/viewgraph.md). Progress on stderr.

#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "cost_model_training.h"

namespace visnav::cli {

namespace {

void progressBar(const std::string& stage, int done, int total) {
  constexpr int kWidth = 30;
  const int filled = kWidth * done / std::max(1, total);
  std::cerr << "\r" << stage << " [" << std::string(std::size_t(filled), '#')
            << std::string(std::size_t(kWidth - filled), '.') << "] " << done << "/" << total
            << "   " << (done >= total ? "\n" : "") << std::flush;
}

}  // namespace

int viewgraphCommand(const std::vector<std::string>& args) {
  if (args.empty() || args[0] != "train") throw UsageError("viewgraph: the subcommand is 'train'");
  const CliArgs a({args.begin() + 1, args.end()},
                  {"scene", "runs", "seed", "held-out", "out", "json"}, {});
  const std::string scene = a.value("scene").value_or("globe");
  if (scene != "globe" && scene != "cylinder" && scene != "cuboid")
    throw UsageError("viewgraph train: --scene must be globe, cylinder or cuboid, not '" + scene +
                     "'");
  bench::CostModelTrainingOptions o;
  o.runs.seed = a.unsignedValue("seed", 1);
  const auto scenario = bench::scenarioByName(scene, o.runs.seed);
  o.runs.runs = int(a.unsignedValue("runs", std::uint64_t(scenario.trainingRuns)));
  if (o.runs.runs < 4) throw UsageError("viewgraph train: --runs must be at least 4");
  if (const auto h = a.value("held-out")) {
    o.heldOut = std::stod(*h);
    if (!(o.heldOut >= 0.3 && o.heldOut < 1.0))
      throw UsageError("viewgraph train: --held-out must be in [0.3, 1), not " + *h);
  }
  o.progress = [](int done, int total) { progressBar("recording runs", done + 1, total); };
  const auto t = bench::trainCostModel(scenario, o);
  std::cout << "cost model on " << scene << ": " << t.stats.runs << " runs (" << t.stats.converged
            << " converged), " << t.stats.samples << " samples, " << t.split.trainRuns
            << " runs for training, " << t.split.testRuns << " held out; " << std::fixed
            << std::setprecision(1) << t.seconds << " s\n";
  std::cout << std::setprecision(2)
            << "\nPearson correlation with the iterations to go (table 6.1)\n";
  for (const auto& c : t.correlations)
    std::cout << "  " << std::left << std::setw(9) << c.name << std::right << std::setw(6) << c.r
              << "\n";
  std::cout << std::setprecision(4)
            << "\n                RMSE train  RMSE test  correlation (table 6.2)\n"
            << "  f(I)          " << std::setw(10) << t.scoreWithout.rmseTrain << std::setw(11)
            << t.scoreWithout.rmseTest << std::setw(13) << t.scoreWithout.rTest << "\n"
            << "  f(I), c(I)    " << std::setw(10) << t.scoreWith.rmseTrain << std::setw(11)
            << t.scoreWith.rmseTest << std::setw(13) << t.scoreWith.rTest << "\n";
  if (const auto out = a.value("out")) {
    writeText(*out, t.withCriteria.serialize());
    std::cout << "model written to " << *out << "\n";
  }
  if (const auto j = a.value("json")) writeJson(*j, bench::costModelJson(t));
  return 0;
}

}  // namespace visnav::cli
