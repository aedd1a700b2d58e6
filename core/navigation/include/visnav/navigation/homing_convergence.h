#pragma once
// Convergence of visual homing from image errors alone: |lateral|, |longitudinal| and |heading|
// of PlanarHomingErrors below their thresholds for `consecutive` steps in a row.

#include "visnav/navigation/homing_errors.h"

namespace visnav::navigation {

struct HomingThresholds {
  double lateral = 0.02;       ///< units of the feature distance (~2.6 cm at 1.3 m)
  double longitudinal = 0.01;  ///< likewise (1.3 cm at 1.3 m)
  double heading = 0.03;       ///< rad (1.7 deg)
  int consecutive = 5;
};

class HomingConvergence {
 public:
  explicit HomingConvergence(HomingThresholds t = {}) : t_(t) {}
  /// Counts a step; true once the errors stayed inside for `consecutive` steps (and stays true
  /// while they stay inside). An invalid step resets the count.
  bool update(const PlanarHomingErrors& e);
  void reset() { count_ = 0; }
  const HomingThresholds& thresholds() const { return t_; }

 private:
  HomingThresholds t_;
  int count_ = 0;
};

}  // namespace visnav::navigation
