#include "visnav/sim/convergence_tally.h"

#include <algorithm>
#include <numbers>

namespace visnav::sim {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  double m = *mid;
  if (v.size() % 2 == 0) m = 0.5 * (m + *std::max_element(v.begin(), mid));
  return m;
}

double medianOfLast(const std::vector<double>& v, int window) {
  const std::size_t w = std::min<std::size_t>(std::size_t(std::max(1, window)), v.size());
  return median({v.end() - std::ptrdiff_t(w), v.end()});
}

}  // namespace

void ConvergenceTally::record(int i, const TaskSpaceError& task, servo::ServoState state) {
  constexpr double kDeg = 180.0 / std::numbers::pi;
  mm_.push_back(task.translationNorm() * 1e3);
  deg_.push_back(task.angle() * kDeg);
  within_ = (mm_.back() < s_.convergedMm && deg_.back() < s_.convergedDeg) ? within_ + 1 : 0;
  if (within_ >= s_.hold && !converged_) {
    converged_ = true;
    iterations_ = i - s_.hold + 1;
  }
  if (state == servo::ServoState::Converged) {
    if (!controllerConverged_) controllerIterations_ = i;
    controllerConverged_ = true;
    ++convergedFor_;
  } else {
    convergedFor_ = 0;
  }
}

bool ConvergenceTally::stopRequested() const {
  return s_.stopAfterConverged > 0 && convergedFor_ >= s_.stopAfterConverged;
}

double ConvergenceTally::residualMm() const {
  return medianOfLast(mm_, s_.residualWindow);
}
double ConvergenceTally::residualDeg() const {
  return medianOfLast(deg_, s_.residualWindow);
}

std::string ConvergenceTally::failure(int iterationsRun, const std::string& lastReason) const {
  std::string f = "not converged in " + std::to_string(iterationsRun) + " iterations (residual " +
                  std::to_string(residualMm()) + " mm, " + std::to_string(residualDeg()) + " deg)";
  if (!lastReason.empty()) f += "; last controller note: " + lastReason;
  return f;
}

}  // namespace visnav::sim
