#include "visnav/viewgraph/training_convergence.h"

#include <algorithm>
#include <cmath>

namespace visnav::viewgraph {

bool TrainingConvergence::update(const servo::DofArray& errors) {
  double mean = 0.0, largest = 0.0;
  for (const double e : errors) {
    mean += std::abs(e) / 6.0;
    largest = std::max(largest, std::abs(e));
  }
  if (!started_) {
    started_ = true;
    threshold_ = fraction_ * mean;
  }
  return largest <= threshold_;
}

}  // namespace visnav::viewgraph
