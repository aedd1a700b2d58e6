#include "visnav/viewgraph/cost_model_evaluation.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>

namespace visnav::viewgraph {

double pearson(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2) return 0.0;
  const double n = double(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n;
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0.0;  // eq. 6.7
}

ErrorRanges rangesOf(const std::vector<CostSample>& samples) {
  ErrorRanges r;
  for (const auto& s : samples)
    if (s.criteria.valid) r.include(s.criteria.errors);
  return r;
}

RunSplit splitByRun(const std::vector<CostSample>& samples, double heldOut, std::uint64_t seed) {
  std::set<int> ids;
  for (const auto& s : samples) ids.insert(s.run);
  std::vector<int> runs(ids.begin(), ids.end());
  std::mt19937_64 rng(seed);
  std::shuffle(runs.begin(), runs.end(), rng);
  const auto nTest = std::size_t(std::ceil(std::clamp(heldOut, 0.0, 1.0) * double(runs.size())));
  const std::set<int> test(runs.begin(), runs.begin() + long(std::min(nTest, runs.size())));
  RunSplit split;
  split.testRuns = int(test.size());
  split.trainRuns = int(runs.size() - test.size());
  for (const auto& s : samples) (test.count(s.run) ? split.test : split.train).push_back(s);
  return split;
}

namespace {

struct Fit {
  double rmse = 0.0, r = 0.0;
};

Fit fit(const CostModel& model, const std::vector<CostSample>& samples) {
  std::vector<double> predicted, truth;
  double se = 0.0;
  for (const auto& s : samples) {
    predicted.push_back(model.predict(s.criteria));
    truth.push_back(s.iterationsToGo);
    se += std::pow(predicted.back() - truth.back(), 2);
  }
  Fit f;
  f.rmse = samples.empty() ? 0.0 : std::sqrt(se / double(samples.size()));
  f.r = pearson(predicted, truth);
  return f;
}

}  // namespace

CostModelScore scoreCostModel(const CostModel& model, const RunSplit& split) {
  const Fit train = fit(model, split.train), test = fit(model, split.test);
  CostModelScore s;
  s.rmseTrain = train.rmse / model.scale();
  s.rmseTest = test.rmse / model.scale();
  s.rmseTestIterations = test.rmse;
  s.rTrain = train.r;
  s.rTest = test.r;
  return s;
}

std::vector<CriterionCorrelation> criterionCorrelations(const std::vector<CostSample>& samples,
                                                        const ErrorRanges& ranges) {
  const std::vector<std::string> names{"df_x",     "df_y",  "df_z", "df_alpha", "df_beta",
                                       "df_gamma", "f_hat", "C",    "C_n",      "E_u",
                                       "E_v",      "|u|",   "|v|",  "sigma_u",  "sigma_v"};
  std::vector<std::vector<double>> columns(names.size());
  std::vector<double> cost;
  for (const auto& s : samples) {
    ControlCriteria c = s.criteria;
    renormalise(c, ranges);
    const auto& v = c.pair.current;
    const double row[] = {c.normalisedErrors[0],
                          c.normalisedErrors[1],
                          c.normalisedErrors[2],
                          c.normalisedErrors[3],
                          c.normalisedErrors[4],
                          c.normalisedErrors[5],
                          c.summedError,
                          double(c.pair.correspondences),
                          c.pair.normalisedCorrespondences,
                          v.entropyU,
                          v.entropyV,
                          v.centroidDeviationUNorm,
                          v.centroidDeviationVNorm,
                          v.spreadU,
                          v.spreadV};
    for (std::size_t j = 0; j < names.size(); ++j) columns[j].push_back(row[j]);
    cost.push_back(s.iterationsToGo);
  }
  std::vector<CriterionCorrelation> out;
  for (std::size_t j = 0; j < names.size(); ++j)
    out.push_back({names[j], pearson(columns[j], cost)});
  return out;
}

}  // namespace visnav::viewgraph
