#include "visnav/servo/convergence_monitor.h"

#include <cmath>

namespace visnav::servo {

bool ConvergenceMonitor::update(const std::vector<double>& errors, bool valid) {
  bool below = valid && errors.size() == thresholds_.size();
  for (std::size_t i = 0; below && i < errors.size(); ++i)
    below = std::isfinite(errors[i]) && std::abs(errors[i]) < thresholds_[i];
  count_ = below ? count_ + 1 : 0;
  return converged();
}

}  // namespace visnav::servo
