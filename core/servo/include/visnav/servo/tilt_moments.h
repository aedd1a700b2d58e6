#pragma once
// f_alpha, f_beta: the moments for the rotations about the camera's x and y axes (eq. 5.3-5.5).
// The lengths of the lines between pairs of current (back-rotated) features, weighted by the
// position of the pair in the REFERENCE image: (-v_ref,i - v_ref,j) for f_alpha,
// (-u_ref,i - u_ref,j) for f_beta, normalised by the sum of all lengths.

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace visnav::servo {

struct TiltMoments {
  double alpha = 0.0;  ///< f_alpha, pixels (eq. 5.3)
  double beta = 0.0;   ///< f_beta, pixels (eq. 5.4)
};

/// eq. 5.3-5.5 for the line lengths of `points` (centred pixels) and the pair weights of
/// `reference` (same order); nullopt when fewer than 2 points or every length is 0.
std::optional<TiltMoments> tiltMoments(const std::vector<Eigen::Vector2d>& points,
                                       const std::vector<Eigen::Vector2d>& reference);

/// d f_alpha / d theta_x and d f_beta / d theta_y (pixels per radian) at the reference view:
/// the diagonal of eq. B.8 / B.9 evaluated exactly with the rotational part of the point
/// interaction matrix (eq. 2.16), which needs no depth. Used to express the tilt errors in
/// radians. nullopt when degenerate.
std::optional<Eigen::Vector2d> tiltSensitivity(const std::vector<Eigen::Vector2d>& reference,
                                               double focal);

}  // namespace visnav::servo
