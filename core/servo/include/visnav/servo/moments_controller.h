#pragma once
// Visual servoing with generic image moments (table B.1): one PD law per DOF on the normalised
// moment errors (eq. 5.23), the twist commanded in the roll-compensated frame and rotated back
// into the camera frame by Delta f_gamma (eq. 5.21 as fixed in docs/thesis-errata.md).

#include <optional>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/servo/convergence_monitor.h"
#include "visnav/servo/generic_moments.h"
#include "visnav/servo/visual_servo_controller.h"

namespace visnav::servo {

/// eq. 5.23: twist_i = -(kp_i e_i + kd_i de_i/dt) on the normalised errors of generic_moments.h.
/// Translation gains in m/s per unit error (= loop rate x distance), rotation gains in 1/s.
struct MomentGains {
  /// Hand-tuned defaults (like table B.1, which gives the structure but no numbers): loop rate 5 /s
  /// at the reference distance 0.5 m for x, y, z (k = 5 /s x 0.5 m), 5 /s for the rotations; no D
  /// part (with 40 ms iterations and a matched subset that changes, the backward difference mostly
  /// adds noise; the D gains are there for tuning).
  DofArray kp{2.5, 2.5, 2.5, 5.0, 5.0, 5.0};
  DofArray kd{0, 0, 0, 0, 0, 0};
};

struct MomentsControllerSettings {
  GenericMomentsSettings moments;
  MomentGains gains;
  VelocityLimits limits;
  /// Convergence thresholds on |e_i| (normalised: 1e-3 of the distance ~ 0.5 mm at 0.5 m;
  /// radians for the rotations).
  DofArray thresholds{1e-3, 1e-3, 2e-3, 3e-3, 3e-3, 3e-3};
  int consecutive = 10;
  double dt = 0.04;  ///< s, for the D part
  /// Command the twist in the roll-compensated frame and rotate it back (errata eq. 5.21);
  /// false commands it in the raw camera frame (negative control).
  bool rollCompensatedTwist = true;
};

class MomentsController final : public VisualServoController {
 public:
  MomentsController(const geometry::CameraIntrinsics& camera,
                    MomentsControllerSettings settings = {});

  ServoOutput compute(const vision::FeatureSet& current, const vision::FeatureSet& reference,
                      const std::vector<vision::FeatureMatch>& matches) override;
  void reset() override;
  std::string name() const override;
  std::vector<std::string> errorNames() const override;

  const MomentsControllerSettings& settings() const { return settings_; }
  /// The moment errors of the last compute() (for plots and tests).
  const MomentErrors& lastErrors() const { return last_; }

 private:
  geometry::CameraIntrinsics camera_;
  MomentsControllerSettings settings_;
  ConvergenceMonitor monitor_;
  std::optional<DofArray> previous_;
  MomentErrors last_;
};

}  // namespace visnav::servo
