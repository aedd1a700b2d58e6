#include "visnav/viewgraph/m_estimator.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "visnav/viewgraph/viewgraph_error.h"

namespace visnav::viewgraph {

namespace {

double median(std::vector<double> v) {
  const auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(v.begin(), mid));
}

}  // namespace

double gemanMcClureRho(double residual, double sigma) {
  const double e2 = residual * residual;
  return e2 / (sigma * sigma + e2);  // eq. 6.11
}

double gemanMcClureWeight(double residual, double sigma) {
  const double s2 = sigma * sigma, d = s2 + residual * residual;
  return s2 * s2 / (d * d);
}

double robustSigma(const std::vector<double>& residuals, double floor) {
  if (residuals.empty()) return floor;
  std::vector<double> a(residuals.size());
  std::transform(residuals.begin(), residuals.end(), a.begin(),
                 [](double e) { return std::abs(e); });
  return std::max(floor, 1.4826 * median(std::move(a)));
}

MEstimate mEstimateLocation(const std::vector<Eigen::VectorXd>& samples,
                            const MEstimatorSettings& settings) {
  if (samples.empty()) throw ViewGraphError("M-estimator: no samples");
  const Eigen::Index dim = samples.front().size();
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (samples[i].size() != dim || dim == 0)
      throw ViewGraphError("M-estimator: sample " + std::to_string(i) + " has dimension " +
                           std::to_string(samples[i].size()) + ", sample 0 has " +
                           std::to_string(dim));
  MEstimate out;
  out.value.resize(dim);
  std::vector<double> column(samples.size());
  for (Eigen::Index d = 0; d < dim; ++d) {
    for (std::size_t i = 0; i < samples.size(); ++i) column[i] = samples[i](d);
    out.value(d) = median(column);
  }
  std::vector<double> residuals(samples.size());
  out.weights.assign(samples.size(), 1.0);
  for (out.iterations = 0; out.iterations < settings.maxIterations; ++out.iterations) {
    for (std::size_t i = 0; i < samples.size(); ++i) residuals[i] = (samples[i] - out.value).norm();
    out.sigma = settings.scale * robustSigma(residuals, settings.minSigma);  // sigma_e (eq. 6.10)
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(dim);
    double total = 0.0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      out.weights[i] = gemanMcClureWeight(residuals[i], out.sigma);
      sum += out.weights[i] * samples[i];
      total += out.weights[i];
    }
    if (!(total > 0)) break;
    const Eigen::VectorXd next = sum / total;
    const double step = (next - out.value).norm();
    out.value = next;
    if (step < settings.tolerance) {
      ++out.iterations;
      break;
    }
  }
  return out;
}

}  // namespace visnav::viewgraph
