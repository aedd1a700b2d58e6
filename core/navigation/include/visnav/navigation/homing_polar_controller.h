#pragma once
// Controller (c): homography polar control on a virtual camera plane (thesis sec. 4.4.3,
// table 4.3): the robot rotation Delta Theta_R from the decomposition, the bearing alpha of the
// goal (eq. 4.23), a distance rho scaled by the centroid deviations (eq. 4.24) and the linear
// law (eq. 4.25)
//   v = k1 rho,   omega = k2 Delta Theta_R + k3 alpha,
// which is the polar-coordinate law of [6] (Astolfi) with k2 = k_beta < 0 and
// k3 = k_alpha - k_beta: stable for k1 > 0, k2 < 0, k3 + k2 > k1 / d. When the goal lies behind
// (|alpha| > 90 deg) the robot backs up (v < 0, alpha turned by 180 deg). Saturated (eq. 4.15).
// Deviations (docs/thesis-errata.md): alpha is measured from the heading, atan2(-t_x, t_z), not
// arctan(t_z / t_x); rho = |(Delta f_x, Delta f_z)| without the factor t (|t/d| itself vanishes
// at the goal, which would make v quadratic in the distance there); and at the goal, where the
// bearing alpha is undefined (rho -> 0), a final alignment (rho < rhoAlign, left again above
// 2 rhoAlign) drives straight on the longitudinal error and turns on Delta Theta_R only.

#include "visnav/navigation/homing_controller.h"
#include "visnav/navigation/homing_convergence.h"
#include "visnav/navigation/homing_errors.h"

namespace visnav::navigation {

struct PolarHomingSettings {
  double k1 = 0.4;   ///< m/s per unit rho (rho in units of the feature distance)
  double k2 = -0.3;  ///< 1/s on Delta Theta_R (k_beta)
  double k3 = 1.1;   ///< 1/s on alpha (k_alpha - k_beta)
  bool allowReverse = true;
  double rhoAlign = 0.05;  ///< rho below which only the heading is corrected
  double kAlign = 1.0;     ///< 1/s on Delta Theta_R in the final alignment
  HomingLimits limits;
  HomingThresholds thresholds;
  HomingErrorSettings errors;
};

class PolarHomingController final : public HomingControl {
 public:
  explicit PolarHomingController(PolarHomingSettings s = {}) : s_(s), conv_(s.thresholds) {}
  HomingController kind() const override { return HomingController::Polar; }
  int minimumFeatures() const override { return 4; }
  HomingCommand step(const HomingStepInput& input) override;
  void reset() override {
    conv_.reset();
    aligning_ = false;
  }
  std::vector<std::string> errorNames() const override;
  const PlanarHomingErrors& lastErrors() const { return last_; }

 private:
  PolarHomingSettings s_;
  HomingConvergence conv_;
  PlanarHomingErrors last_;
  bool aligning_ = false;
};

}  // namespace visnav::navigation
