#pragma once
// The image errors of visual homing on a virtual camera plane, shared by controllers (b) and (c)
// (thesis tables 4.2 and 4.3, steps 1-4): the homography between the matched reference and
// current points on the plane, decomposed into the robot rotation Delta Theta_R and a scaled
// translation; the current points back-rotated by it (eq. 4.16); the centroids (eq. 4.17, with
// the decoupled weights of ch. 5) and, on the vertical plane, the mean pair distance (eq. 5.7)
// for the longitudinal error. Computed by core/servo's virtualPlaneErrors (table 5.2) on the
// virtual points. All from images; no ground truth, no odometry.

#include <string>
#include <vector>

#include "visnav/navigation/homing_controller.h"

namespace visnav::navigation {

/// The partial pose of the current virtual camera relative to the reference one, in the
/// reference (goal) frame, in units of the distance of the features from the virtual camera
/// (the plane distance on the vertical plane, the height above the camera on the horizontal).
/// Which estimate back-rotated the points (step 1).
enum class HomingErrorModel { Homography, Epipolar };

struct PlanarHomingErrors {
  bool valid = false;
  HomingErrorModel model = HomingErrorModel::Homography;
  std::string reason;  ///< why not valid
  int matches = 0, inliers = 0;
  double lateral = 0.0;       ///< + the current pose is to the RIGHT of the goal (Delta f_x)
  double longitudinal = 0.0;  ///< + the current pose is AHEAD of the goal (Delta f_z)
  double heading = 0.0;  ///< Delta Theta_R: rad the robot must turn to the goal heading, + left
  /// Bearing of the goal from the current heading, rad, + left: from the decomposition's
  /// translation (eq. 4.23) when |t| >= minTranslation, else from lateral/longitudinal.
  double bearing = 0.0;
  bool bearingFromTranslation = false;
  double translationNorm = 0.0;  ///< |t / d| of the decomposition
};

struct HomingErrorSettings {
  double focal = 500.0;  ///< px: scales the normalised points for RANSAC's pixel threshold
  double ransacThresholdPx = 2.0;
  double minTranslation = 0.1;  ///< |t/d| below which the bearing comes from the centroids
  /// The essential matrix replaces the homography when the homography's inliers are fewer than
  /// this share of the essential matrix's (features on several planes); 0: homography only
  /// (the thesis's step 1, and the negative control).
  double epipolarShare = 0.8;
};

PlanarHomingErrors planarHomingErrors(const std::vector<HomingPair>& pairs, VirtualPlaneKind plane,
                                      const HomingErrorSettings& settings = {});

}  // namespace visnav::navigation
