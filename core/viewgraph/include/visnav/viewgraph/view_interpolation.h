#pragma once
// The interpolation between three neighbouring reference directions by the interior angles of
// feature triangles (sec. 6.5): FSI on one hemisphere (eq. 6.9), SII over all radii (eq. 6.12),
// both in the neighbours' barycentric coordinates. PoseEstimator runs them on the matched
// features of the neighbour views; they are public for tests on angles with a known answer.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "visnav/viewgraph/pose_estimation.h"

namespace visnav::viewgraph {

/// The interior angles of the feature triangles in the current image and in each reference view.
struct TriangleAngles {
  std::vector<Eigen::Vector3d> current;                 ///< per triangle
  std::vector<std::vector<Eigen::Vector3d>> reference;  ///< [reference][triangle]
  /// Per triangle: interiorAngleVariance of its current angles (deg^2 per px^2 of feature
  /// noise). Empty: every triangle counts the same.
  std::vector<double> variance;
};

/// The features matched in the current view and in every one of `references` (their matches from
/// the current view, query = current), grouped into triangles in the current image.
TriangleAngles triangleAngles(const ViewImage& current, const std::vector<const ViewImage*>& refs,
                              const std::vector<const std::vector<vision::FeatureMatch>*>& matches,
                              const TriangleSettings& settings);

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

/// The distance from the features' scale (sigma ~ 1 / depth, sec. 5.1). Per feature matched in
/// the current view and in one direction's views on every radius, 1 / sigma is a line in the
/// radius (exactly so for a point at depth r - z along the direction); the current sigma then
/// gives the feature's radius. The estimate is the median over the features of every direction,
/// its standard error 1.4826 MAD / sqrt(n). `refs[j * radii.size() + k]`: direction j, radius k.
/// None for ORB features, whose scale is their pyramid level's.
struct ScaleRadius {
  bool ok = false;  ///< at least 3 features
  double radius = 0.0;
  double stdError = 0.0;  ///< m
  int features = 0;
};
ScaleRadius scaleRadius(const ViewImage& current, const std::vector<const ViewImage*>& refs,
                        const std::vector<const std::vector<vision::FeatureMatch>*>& matches,
                        const std::vector<double>& radii);

struct InterpolationFit {
  bool ok = false;
  Eigen::Vector3d lambda = Eigen::Vector3d::Constant(1.0 / 3.0);  ///< barycentric, sums to 1
  double radius = 0.0;
  /// SII: the radius's standard error from the fit's covariance, m (or the scale's, below).
  double radiusStdError = 0.0;
  /// SII: the radius is the features' scale's (ScaleRadius), whose standard error was smaller.
  bool radiusFromScale = false;
  int triangles = 0;
  std::string failure;
};

/// FSI: `a.reference` holds the three neighbours on one hemisphere. Per triangle the linear
/// interpolation of eq. 6.9 in (lambda_2, lambda_3), then the M-estimator over the triangles.
InterpolationFit fixedScaleInterpolation(const TriangleAngles& a, const PoseEstimationSettings& s);

/// SII: `a.reference[j * radii.size() + k]` is neighbour j on radius k. Per triangle and
/// neighbour each angle is fitted as m exp(b r); eq. 6.12 is minimised over (lambda, r), r within
/// the reference radii, jointly over the triangles with the Geman-McClure weights.
/// `scale`: the radius from the features' scale; it replaces the fit's radius (and lambda is
/// solved again there) when its standard error is the smaller.
InterpolationFit scaleInvariantInterpolation(const TriangleAngles& a,
                                             const std::vector<double>& radii,
                                             const PoseEstimationSettings& s,
                                             const ScaleRadius* scale = nullptr);

}  // namespace visnav::viewgraph
