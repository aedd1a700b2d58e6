#pragma once
// The six generic image moments of table B.1 as NORMALISED errors between the current view and
// the reference subset matched in it (sec. 6.1), in the roll-compensated frame (eq. 5.2):
//
//   e_x = -sum w_i (u_i - u_ref,i) / f   ~ Delta x / z    (eq. 5.10, weights eq. 5.14 / 5.19)
//   e_y = -sum w_i (v_i - v_ref,i) / f   ~ Delta y / z
//   e_z = 1 - f_ref,z / f_z              ~ Delta z / z*   (eq. 5.6, or f_zd of eq. 5.7)
//   e_alpha = (f_alpha - f_ref,alpha) / (d f_alpha / d alpha)   ~ Delta alpha, rad (eq. 5.3)
//   e_beta  = (f_beta - f_ref,beta) / (d f_beta / d beta)       ~ Delta beta, rad (eq. 5.4)
//   e_gamma = Delta f_gamma                                     ~ Delta gamma, rad (eq. 5.1)
//
// Each error approximates the pose error of the current camera relative to the reference one
// along its own axis, signed along the camera's axes (Delta z > 0: the camera is closer than in
// the reference), translations in units of the distance, rotations in radians, so one
// threshold and one gain scale fit every DOF. Because sum w_i u_i = 0 by construction, e_x is
// the thesis's f_ref,x - f_x (the weighted reference centroid) scaled by -1/f.

#include <array>
#include <string>

#include "visnav/servo/depth_moment.h"
#include "visnav/servo/matched_pairs.h"
#include "visnav/servo/roll_moment.h"
#include "visnav/servo/weighted_centroid.h"

namespace visnav::servo {

/// Index of each DOF in moment errors, gains and twists: x, y, z, alpha (about x), beta (about
/// y), gamma (about the optical axis), the order of eq. 5.21.
enum Dof : int { kX = 0, kY, kZ, kAlpha, kBeta, kGamma };
using DofArray = std::array<double, 6>;

enum class MomentDofs { Four, Six };

struct GenericMomentsSettings {
  MomentDofs dofs = MomentDofs::Six;
  /// Weights of f_x, f_y; the 6-DOF weights decouple alpha/beta too.
  CentroidWeights centroid = CentroidWeights::Decoupled6Dof;
  WeightNormalisation normalisation = WeightNormalisation::UnitSum;
  DepthMoment depth = DepthMoment::MeanScale;
  RollAverage roll = RollAverage::CircularMean;
  /// Roll back-rotation (eq. 5.2) before the other moments; off only as a negative control.
  bool backRotation = true;
  double focal = 600.0;  ///< pixels
  /// When the matched subset leaves the tilt moments unobservable (a thin overlap strip, as
  /// between two reference views of a sphere one grid step apart), servo x, y, z and gamma
  /// with the tilt errors at zero until the tilts come into view (true), or hold still (false).
  bool servoWithoutTilt = false;
};

struct MomentErrors {
  DofArray e{};  ///< normalised errors (see the file comment); 0 for DOFs not computed
  int matches = 0;
  bool valid = false;
  std::string reason;  ///< why not valid
  bool centroidDegenerate = false;
  /// false: the tilt moments were unobservable and their errors are 0 (servoWithoutTilt).
  bool tiltObservable = true;
  double deltaFGamma = 0.0;  ///< rad, the back-rotation that was applied
};

/// Minimum matches: 3 for 6 DOF (tilt moments need a triangle), 2 for 4 DOF.
int minimumMatches(MomentDofs dofs);

MomentErrors momentErrors(const MatchedPairs& pairs, const GenericMomentsSettings& settings);

}  // namespace visnav::servo
