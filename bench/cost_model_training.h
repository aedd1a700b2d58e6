#pragma once
// The cost model's whole training protocol (sec. 6.2.1), shared by `visnav-cli viewgraph
// train`, `bench viewgraph` and the tests: record runs, split them by run, train the network
// with and without the criteria on the same split, score both on the held-out runs and
// correlate each criterion with the cost (tables 6.1 and 6.2).

#include <functional>
#include <nlohmann/json_fwd.hpp>

#include "global_servo_episode.h"
#include "visnav/viewgraph/cost_model_evaluation.h"

namespace visnav::bench {

struct CostModelTrainingOptions {
  CostRunSettings runs;
  double heldOut = 0.3;  ///< fraction of runs held out of training
  viewgraph::CostModelSettings model;
  /// (done, total) while recording runs.
  std::function<void(int, int)> progress;
};

struct CostModelTraining {
  CostRunStats stats;
  viewgraph::RunSplit split;
  viewgraph::CostModel withCriteria, withoutCriteria;
  viewgraph::CostModelScore scoreWith, scoreWithout;
  std::vector<viewgraph::CriterionCorrelation> correlations;  ///< over the training runs
  double seconds = 0.0;
};

CostModelTraining trainCostModel(const ViewGraphScenario& scenario,
                                 const CostModelTrainingOptions& options);

/// `cost_model` of the bench JSON: r_with_criteria, r_without_criteria, rmse_test, ...
nlohmann::json costModelJson(const CostModelTraining& t);

}  // namespace visnav::bench
