#pragma once
// The convergence rule of the cost model's training runs (sec. 6.2.1): a run towards a reference
// view has converged once every image error is within 10 % of the errors' average initial value,
//   max_i |e_i(t)| <= 0.1 * mean_i |e_i(0)|,
// on the moment errors of servo/generic_moments.h (translations in units of the distance,
// rotations in radians: one scale for all six). FCRVS switches by the same rule.

#include "visnav/servo/generic_moments.h"

namespace visnav::viewgraph {

class TrainingConvergence {
 public:
  explicit TrainingConvergence(double fraction = 0.1) : fraction_(fraction) {}
  /// The first call sets the initial average; returns whether `errors` meet the rule.
  bool update(const servo::DofArray& errors);
  void reset() { started_ = false; }
  bool started() const { return started_; }
  double threshold() const { return threshold_; }

 private:
  double fraction_;
  bool started_ = false;
  double threshold_ = 0.0;
};

}  // namespace visnav::viewgraph
