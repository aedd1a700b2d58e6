#pragma once
// Classical image-based visual servoing (sec. 2.3): the point-feature interaction matrix
// (eq. 2.16) stacked over the matched features and the pseudo-inverse law (eq. 2.15),
// v = -k J+ (f - f_ref), with the depth taken at the desired pose, the current pose or their
// mean, and optionally the thesis's trust-region gain (eq. 2.18). The baseline that shows camera
// retreat at large rotations about the optical axis.

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/servo/convergence_monitor.h"
#include "visnav/servo/visual_servo_controller.h"

namespace visnav::servo {

enum class IbvsDepth {
  Desired,  ///< z* of every point (static J, the thesis's first variant)
  Current,  ///< z_i = z* sigma_ref,i / sigma_i: the current depth from the augmented feature's
            ///< scale (fig. 5.2), no ground truth
  Mean      ///< (z_i + z*) / 2, the algebraic mean of current and goal depth
};

struct IbvsSettings {
  IbvsDepth depth = IbvsDepth::Current;
  double desiredDepth = 0.5;  ///< m, z* (the reference view's distance, known from teaching)
  double gain = 2.0;          ///< k of eq. 2.15, 1/s
  /// eq. 2.18: k_a = min(1, a_k / l_k) with l_k the largest predicted pixel step of one
  /// iteration; a_k in pixels.
  bool trustRegion = false;
  double maxPixelStep = 8.0;
  double dt = 0.04;
  VelocityLimits limits;
  int minimumFeatures = 4;
  double threshold = 1e-3;  ///< on the RMS normalised point errors in x and in y
  int consecutive = 10;
};

class IbvsController final : public VisualServoController {
 public:
  IbvsController(const geometry::CameraIntrinsics& camera, IbvsSettings settings = {});

  ServoOutput compute(const vision::FeatureSet& current, const vision::FeatureSet& reference,
                      const std::vector<vision::FeatureMatch>& matches) override;
  void reset() override { monitor_.reset(); }
  std::string name() const override;
  std::vector<std::string> errorNames() const override { return {"rms_x", "rms_y"}; }
  const IbvsSettings& settings() const { return settings_; }

 private:
  geometry::CameraIntrinsics camera_;
  IbvsSettings settings_;
  ConvergenceMonitor monitor_;
};

}  // namespace visnav::servo
