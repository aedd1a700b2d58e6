// `visnav-cli viewgraph train [--scene globe|cylinder|cuboid] [--runs N] [--seed S] [--held-out F]
//  [--out MODEL] [--json OUT] [--database DB]`: record servo runs on the scene's reference views,
// train the cost model with and without the control criteria on the same split by run, print
// tables 6.1 and 6.2 and store the model (docs/viewgraph.md); with --database, the view graph
// (views, edges with predicted costs, the model, the goal) as an object set of the database.
// Progress on stderr.

#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.h"
#include "cost_model_training.h"
#include "view_graph_storage.h"
#include "visnav/store/database.h"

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
                  {"scene", "runs", "seed", "held-out", "out", "json", "database"}, {});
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
  // The database first: one that cannot be opened is refused before the training runs.
  std::optional<store::Database> db;
  if (const auto file = a.value("database")) db.emplace(store::Database::open(*file));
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
  if (db) {
    // The edges costed by the model as stored (its text rounds the weights), so that a graph
    // rebuilt from the stored model has exactly the stored costs.
    const auto stored = viewgraph::CostModel::deserialize(t.withCriteria.serialize());
    const auto graph = bench::viewGraph(scenario, stored);
    const auto id =
        app::saveViewGraph(*db, 0, scene + " view graph (seed " + std::to_string(o.runs.seed) + ")",
                           graph, stored, scenario.goal, scenario.camera);
    std::cout << "view graph stored in " << db->path().string() << " as object set " << id << " ("
              << graph.size() << " views, " << graph.edges().size() << " edges)\n";
  }
  return 0;
}

}  // namespace visnav::cli
