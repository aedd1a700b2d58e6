#pragma once
// f_alpha, f_beta: the moments for the rotations about the camera's x and y axes (eq. 5.3-5.5).
// The lengths of the lines between pairs of current (back-rotated) features, weighted by the
// position of the pair in the REFERENCE image: (-v_ref,i - v_ref,j) for f_alpha,
// (-u_ref,i - u_ref,j) for f_beta, normalised by the sum of all lengths.

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace visnav::servo {

/// Everything the tilt errors need for one (current, reference) pair, from one pass over the
/// feature pairs (each O(n^2) sum once, not once per quantity).
struct TiltMoments {
  double alpha = 0.0;     ///< f_alpha of the current features, pixels (eq. 5.3)
  double beta = 0.0;      ///< f_beta of the current features, pixels (eq. 5.4)
  double alphaRef = 0.0;  ///< f_alpha of the reference features
  double betaRef = 0.0;   ///< f_beta of the reference features
  /// d f_alpha / d theta_x and d f_beta / d theta_y (pixels per radian) at the reference view:
  /// the diagonal of eq. B.8 / B.9 evaluated exactly with the rotational part of the point
  /// interaction matrix (eq. 2.16), which needs no depth. Expresses the tilt errors in radians.
  Eigen::Vector2d sensitivity = Eigen::Vector2d::Zero();
};

/// eq. 5.3-5.5 for the line lengths of `current` and of `reference` (centred pixels, the same
/// order) with the pair weights of `reference`, and the sensitivity for `focal` (pixels).
/// nullopt when fewer than 3 points, every length is 0 or the sensitivity is not finite.
std::optional<TiltMoments> tiltMoments(const std::vector<Eigen::Vector2d>& current,
                                       const std::vector<Eigen::Vector2d>& reference, double focal);

}  // namespace visnav::servo
