#pragma once
// The interpolation between three neighbouring reference directions by the interior angles of
// feature triangles (sec. 6.5): FSI on one hemisphere (eq. 6.9), SII over all radii (eq. 6.12),
// both in the neighbours' barycentric coordinates. PoseEstimator runs them on the matched
// features of the neighbour views; they are public for tests on angles with a known answer.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "visnav/viewgraph/pose_estimation.h"
#include "visnav/viewgraph/radius_curve.h"
#include "visnav/viewgraph/scale_radius.h"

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

struct InterpolationFit {
  bool ok = false;
  Eigen::Vector3d lambda = Eigen::Vector3d::Constant(1.0 / 3.0);  ///< barycentric, sums to 1
  double radius = 0.0;
  /// SII: the radius's standard error from the fit's covariance, m (or the scale's, below).
  double radiusStdError = 0.0;
  /// SII: the radius is the features' scale's (ScaleRadius), whose standard error was smaller.
  bool radiusFromScale = false;
  /// The covariance of lambda_2, lambda_3 (the fit's unknowns; lambda_1 = 1 - both): FSI's
  /// from the spread of the triangles' estimates, SII's from its least-squares fit.
  Eigen::Matrix2d lambdaCovariance = Eigen::Matrix2d::Zero();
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
