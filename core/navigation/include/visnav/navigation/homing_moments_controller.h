#pragma once
// Controller (b): image moments with the primitive visual behaviours B1-B4 (thesis sec. 4.4.2,
// table 4.2, fig. 4.5), fused into one base command and saturated (eq. 4.15). With
// y = -Delta f_x (+ left of the goal line), l = Delta f_z (+ ahead of the goal), psi = -Delta
// Theta (+ turned left of the goal heading) and the gate g(r) = r / (1 + r):
//   B1 longitudinal (eq. 4.19):  v = -k1 l g(|l| / (|y psi| + eps))
//   B2 orientation  (eq. 4.20):  w =  k2 Delta Theta g(|Delta Theta| / (y^2 + eps))
//   B3 lateral      (eq. 4.21):  v = -k3 y sin(psi) / (1 + l^2 / eps)
//   B4 lateral turn (eq. 4.22):  w = -s k4 y g(|y| / (|psi| + eps)),  s = travel direction
// The thesis's ratios |a / (b c)| divide by products of errors that vanish at the goal
// (docs/thesis-errata.md, table 4.2): here every ratio has eps in its denominator and enters
// through the bounded gate g, so the output is finite everywhere and zero at the goal.
// `regularised = false` uses the literal ratios (negative control: NaN at the goal).

#include "visnav/navigation/homing_controller.h"
#include "visnav/navigation/homing_convergence.h"
#include "visnav/navigation/homing_errors.h"

namespace visnav::navigation {

struct MomentsHomingSettings {
  double k1 = 0.6;    ///< B1, m/s per unit longitudinal error
  double k2 = 1.5;    ///< B2, 1/s
  double k3 = 2.0;    ///< B3, m/s per unit (lateral x sin heading)
  double k4 = 5.0;    ///< B4, rad/s per unit lateral error
  double eps = 0.01;  ///< regularisation of every ratio
  bool regularised = true;
  HomingLimits limits;
  HomingThresholds thresholds;
  HomingErrorSettings errors;
};

/// The four behaviour outputs of one step, for telemetry and tests.
struct MomentsBehaviours {
  double v1 = 0, w2 = 0, v3 = 0, w4 = 0;
};

/// Table 4.2 step 5 on one set of errors (exposed for tests of the regularisation).
MomentsBehaviours momentsBehaviours(const PlanarHomingErrors& e, const MomentsHomingSettings& s);

class MomentsHomingController final : public HomingControl {
 public:
  explicit MomentsHomingController(MomentsHomingSettings s = {}) : s_(s), conv_(s.thresholds) {}
  HomingController kind() const override { return HomingController::Moments; }
  int minimumFeatures() const override { return 4; }
  HomingCommand step(const HomingStepInput& input) override;
  void reset() override { conv_.reset(); }
  std::vector<std::string> errorNames() const override;
  const PlanarHomingErrors& lastErrors() const { return last_; }

 private:
  MomentsHomingSettings s_;
  HomingConvergence conv_;
  PlanarHomingErrors last_;
};

}  // namespace visnav::navigation
