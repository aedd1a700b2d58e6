#pragma once
// How well the cost model and each criterion predict the cost (sec. 6.2.1): Pearson's
// correlation (eq. 6.7) per criterion (table 6.1), the split of the recorded runs into training
// and held-out runs, and train/test RMSE and correlation of a model (table 6.2).

#include <cstdint>
#include <string>
#include <vector>

#include "visnav/viewgraph/cost_model.h"

namespace visnav::viewgraph {

/// eq. 6.7; 0 when either variable is constant or the sizes differ.
double pearson(const std::vector<double>& x, const std::vector<double>& y);

/// Ranges of eq. 6.1 over the samples' errors.
ErrorRanges rangesOf(const std::vector<CostSample>& samples);

struct RunSplit {
  std::vector<CostSample> train, test;
  int trainRuns = 0, testRuns = 0;
};

/// Whole runs to the test set: the run ids are shuffled with `seed` and the first
/// ceil(heldOut x runs) go to the test set.
RunSplit splitByRun(const std::vector<CostSample>& samples, double heldOut, std::uint64_t seed);

struct CostModelScore {
  double rmseTrain = 0.0,
         rmseTest = 0.0;             ///< (predicted - true) / the model's scale, like table 6.2
  double rmseTestIterations = 0.0;   ///< the same in iterations
  double rTrain = 0.0, rTest = 0.0;  ///< predicted vs true
};

CostModelScore scoreCostModel(const CostModel& model, const RunSplit& split);

struct CriterionCorrelation {
  std::string name;
  double r = 0.0;
};

/// Table 6.1: the correlation of each |Delta f_i|, of the summed error (eq. 6.1), of C, C_n,
/// E_u, E_v, |u|, |v|, sigma_u and sigma_v with the iterations to go.
std::vector<CriterionCorrelation> criterionCorrelations(const std::vector<CostSample>& samples,
                                                        const ErrorRanges& ranges);

}  // namespace visnav::viewgraph
