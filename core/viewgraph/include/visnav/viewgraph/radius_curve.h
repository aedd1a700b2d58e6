#pragma once
// SII's model of an interior angle over the distance to the object (sec. 6.5, eq. 6.12), fitted
// through the reference hemispheres' radii (docs/look-then-move.md, docs/thesis-errata.md).

#include <Eigen/Core>
#include <vector>

namespace visnav::viewgraph {

/// SII's model of an interior angle over the radius, fitted per triangle, neighbour and angle
/// through the reference radii by least squares: the thesis's two-parameter exponential
/// m exp(b r); the first order of perspective, m + c / r (a planar triangle's angles depart from
/// their affine values in proportion to its size over the distance); or the second order,
/// m + c / r + d / r^2 (exact through three radii; first order with two).
enum class RadiusModel { Exponential, InverseRadius, InverseQuadratic };

/// One interior angle's three values over the radius (eq. 6.12's model, `RadiusModel`): a
/// polynomial of degree 1 or 2 in x fitted by least squares through the reference radii, x = r
/// on the angles' logarithms (the thesis's m exp(b r)) or x = 1 / r on the angles.
class RadiusCurve {
 public:
  /// ViewGraphError with fewer than two radii.
  RadiusCurve(RadiusModel model, const std::vector<double>& radii);
  /// The coefficients (row d: x^d's, a column per angle) from the angles on each radius.
  Eigen::Matrix3d fit(const std::vector<Eigen::Vector3d>& anglesPerRadius) const;
  /// 1, x(r), x(r)^2 (0 at degree 1): computed once per radius for many evaluations.
  Eigen::RowVector3d powers(double r) const;
  Eigen::Vector3d at(const Eigen::Matrix3d& coefficients, const Eigen::RowVector3d& powers) const;
  Eigen::Vector3d at(const Eigen::Matrix3d& coefficients, double r) const {
    return at(coefficients, powers(r));
  }

 private:
  bool exponential_;
  int degree_;
  Eigen::MatrixXd solve_;  ///< (degree + 1) x radii: the least-squares solution's operator
};

}  // namespace visnav::viewgraph
