#pragma once
// Visual servoing on a virtual camera plane (thesis sec. 5.5, table 5.2): the rotation between
// the current and the reference view from a homography of the matched points (RANSAC, then a
// least-squares fit on the inliers), decomposed with the known plane normal of the reference
// view; the current points back-rotated onto a virtual camera at the current centre with the
// reference orientation; f_x, f_y as weighted centroids (eq. 5.10, weights as eq. 5.14 on the
// virtual points, eq. 5.25) and f_z as the mean pair distance (eq. 5.7) on that plane.
//
// Errors (normalised as generic_moments.h, but translations along the REFERENCE camera's axes):
//   e_x = -sum w_i (u_v,i - u_ref,i) / f ~ Delta x / z,   e_y likewise,
//   e_z = 1 - f_zd,ref / f_zd            ~ Delta z / z*,
//   e_alpha, e_beta, e_gamma = theta u of the estimated rotation ref <- current (rad).
// Needs a calibrated camera (intrinsics) and the plane normal; at least 4 matches.

#include <Eigen/Core>
#include <optional>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/servo/convergence_monitor.h"
#include "visnav/servo/generic_moments.h"
#include "visnav/servo/moments_controller.h"
#include "visnav/servo/visual_servo_controller.h"

namespace visnav::servo {

struct VirtualPlaneSettings {
  /// Unit normal of the object plane in the REFERENCE camera frame, OpenCV's convention
  /// (n . X = d > 0 for the plane's points X): a poster facing the reference camera is (0, 0, 1).
  /// Known from teaching; it picks the physical solution of the decomposition.
  Eigen::Vector3d referenceNormal{0.0, 0.0, 1.0};
  double ransacThresholdPx = 2.0;  ///< RANSAC reprojection threshold
  int minimumFeatures = 4;         ///< a homography needs 4 correspondences (table 5.3)
  /// One P gain per DOF (eq. 5.23 structure; the errors decouple, so each DOF is tuned alone):
  /// m/s per unit error for x, y, z and 1/s for the rotations.
  MomentGains gains;
  VelocityLimits limits;
  /// Thresholds on |e_i|. The homography confuses a tilt with a lateral shift (the perspective
  /// terms of H are the noisy ones): with 0.3 px noise e_x/e_beta and e_y/e_alpha jitter by
  /// ~1.5e-3 per image, anti-correlated, while the loop averages the pose to ~0.03 deg; hence
  /// 2.5e-3 on those four, 1e-3 (0.5 mm at 0.5 m; 0.057 deg) on e_z and e_gamma.
  DofArray thresholds{2.5e-3, 2.5e-3, 1e-3, 2.5e-3, 2.5e-3, 1e-3};
  int consecutive = 10;
  double dt = 0.04;  ///< s, for the D part
};

/// The geometry of one iteration, for tests and plots.
struct VirtualPlaneEstimate {
  bool valid = false;
  std::string reason;
  int matches = 0;
  int inliers = 0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< cRr: X_cur = R X_ref + t
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();       ///< of the chosen decomposition
  /// t / d of the chosen decomposition: the reference camera's origin in the current camera
  /// frame, in units of the reference plane distance d (unreliable as t -> 0).
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  DofArray e{};
};

/// Steps 1-4 of table 5.2 on matched pairs (centred pixels, matched_pairs.h).
VirtualPlaneEstimate virtualPlaneErrors(const MatchedPairs& pairs,
                                        const geometry::CameraIntrinsics& camera,
                                        const VirtualPlaneSettings& settings);

/// Steps 2-4 of table 5.2 for a rotation cRr found by other means (e.g. an essential matrix
/// where the features lie on several planes): the pairs `use` back-rotated by it, the centroid
/// and depth errors and theta u into `out.e`. False with `out.reason` when undefined.
bool virtualPlaneMoments(const MatchedPairs& pairs, const std::vector<int>& use,
                         const Eigen::Matrix3d& rotation, const geometry::CameraIntrinsics& camera,
                         VirtualPlaneEstimate& out);

class VirtualPlaneController final : public VisualServoController {
 public:
  VirtualPlaneController(const geometry::CameraIntrinsics& camera,
                         VirtualPlaneSettings settings = {});

  ServoOutput compute(const vision::FeatureSet& current, const vision::FeatureSet& reference,
                      const std::vector<vision::FeatureMatch>& matches) override;
  void reset() override;
  std::string name() const override { return "virtual-plane"; }
  std::vector<std::string> errorNames() const override;
  const VirtualPlaneSettings& settings() const { return settings_; }
  const VirtualPlaneEstimate& lastEstimate() const { return last_; }

 private:
  geometry::CameraIntrinsics camera_;
  VirtualPlaneSettings settings_;
  ConvergenceMonitor monitor_;
  std::optional<DofArray> previous_;
  VirtualPlaneEstimate last_;
};

}  // namespace visnav::servo
