#pragma once
// f_gamma, the moment for the rotation about the optical axis (eq. 5.1), and the back-rotation
// of the current features into the roll-compensated frame (eq. 5.2).
//
// eq. 5.1 read literally (plain mean of the keypoint orientations) wraps at +-180 deg; VisNav
// takes the circular mean of the per-match wrapped changes phi_cur - phi_ref
// (docs/thesis-errata.md). OpenCV's angle is clockwise-positive in degrees: a camera rolled by
// +gamma about its optical axis (from x towards y) sees every orientation change by -gamma.

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace visnav::servo {

enum class RollAverage { CircularMean, CircularMedian };

/// Delta f_gamma = f_ref,gamma - f_gamma in RADIANS, i.e. the roll of the current camera relative
/// to the reference about the optical axis (positive from x towards y), from the wrapped
/// orientation changes (degrees). nullopt when there are none or they cancel.
std::optional<double> rollError(const std::vector<double>& orientationChangeDeg,
                                RollAverage average = RollAverage::CircularMean);

/// Negative control, eq. 5.1 literally: f_gamma as the plain mean of the absolute orientations
/// (degrees in [0, 360)), Delta f_gamma = f_ref - f in radians. Wraps at 0/360.
double literalRollError(const std::vector<double>& currentPhiDeg,
                        const std::vector<double>& referencePhiDeg);

/// eq. 5.2: rotate the centred current points by Delta f_gamma so that they are aligned with the
/// reference camera's roll: [u'; v'] = [cos -sin; sin cos] [u; v].
std::vector<Eigen::Vector2d> backRotate(const std::vector<Eigen::Vector2d>& points,
                                        double deltaFGamma);

}  // namespace visnav::servo
