#include "cost_model_training.h"

#include <chrono>
#include <nlohmann/json.hpp>

namespace visnav::bench {

CostModelTraining trainCostModel(const ViewGraphScenario& scenario,
                                 const CostModelTrainingOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  CostModelTraining t;
  const auto samples = recordCostRuns(scenario, o.runs, &t.stats, o.progress);
  t.split = viewgraph::splitByRun(samples, o.heldOut, o.runs.seed);
  const viewgraph::ErrorRanges ranges = viewgraph::rangesOf(t.split.train);
  auto with = o.model;
  with.withCriteria = true;
  auto without = o.model;
  without.withCriteria = false;
  t.withCriteria = viewgraph::CostModel::train(t.split.train, ranges, with);
  t.withoutCriteria = viewgraph::CostModel::train(t.split.train, ranges, without);
  t.scoreWith = viewgraph::scoreCostModel(t.withCriteria, t.split);
  t.scoreWithout = viewgraph::scoreCostModel(t.withoutCriteria, t.split);
  t.correlations = viewgraph::criterionCorrelations(t.split.train, ranges);
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return t;
}

nlohmann::json costModelJson(const CostModelTraining& t) {
  nlohmann::json j;
  j["r_with_criteria"] = t.scoreWith.rTest;
  j["r_without_criteria"] = t.scoreWithout.rTest;
  j["rmse_test"] = t.scoreWith.rmseTest;
  j["rmse_train"] = t.scoreWith.rmseTrain;
  j["rmse_test_without_criteria"] = t.scoreWithout.rmseTest;
  j["rmse_train_without_criteria"] = t.scoreWithout.rmseTrain;
  j["rmse_test_iterations"] = t.scoreWith.rmseTestIterations;
  j["runs"] = t.stats.runs;
  j["converged_runs"] = t.stats.converged;
  j["samples"] = t.stats.samples;
  j["train_runs"] = t.split.trainRuns;
  j["test_runs"] = t.split.testRuns;
  j["scale_iterations"] = t.withCriteria.scale();
  j["seconds"] = t.seconds;
  for (const auto& c : t.correlations) j["criterion_correlation"][c.name] = c.r;
  return j;
}

}  // namespace visnav::bench
