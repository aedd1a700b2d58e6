#pragma once
// Model-free pose estimation from reference views (sec. 6.5): the viewpoint (azimuth, elevation,
// radius) of the current image relative to an object, from reference views of known viewpoint
// matched to it. The look stage of look-then-move; local servoing on one reference view is the
// move stage. Methods (table 6.3):
// - SNN: the reference view most similar to the current one, C_r = matches / reference features;
// - WANN: the C_r-weighted mean of the three most similar view directions (eq. 6.8);
// - FSI: interpolation between three neighbouring views on one hemisphere by the interior angles
//   of feature triangles (eq. 6.9), aggregated by the M-estimator (eq. 6.10, 6.11);
// - SII: the same over the reference hemispheres of every radius, each interior angle a function
//   of the radius (radius_curve.h), fitted jointly over all triangles (eq. 6.12 with eq. 6.10);
//   the radius from the features' scale where that is the better determined (scale_radius.h).
// The false-neighbour correction (table 6.3, experiment 3) moves to the triangle of reference
// directions that encloses an estimate falling outside its neighbours' region.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "visnav/viewgraph/interior_angles.h"
#include "visnav/viewgraph/m_estimator.h"
#include "visnav/viewgraph/radius_curve.h"
#include "visnav/viewgraph/reference_view_graph.h"
#include "visnav/viewgraph/view_image.h"
#include "visnav/viewgraph/view_triangle.h"

namespace visnav::viewgraph {

enum class PoseMethod { Snn, Wann, Fsi, Sii };

std::string toString(PoseMethod method);  ///< "snn", "wann", "fsi", "sii"

struct PoseEstimationSettings {
  TriangleSettings triangles;
  MEstimatorSettings mEstimator;
  /// false: a plain mean of the triangles' FSI estimates and a plain least-squares SII fit (the
  /// negative control of the M-estimator).
  bool robust = true;
  bool falseNeighbourCorrection = true;
  int maxCorrections = 3;
  /// An estimate is inside its neighbours' region when every barycentric coordinate is at least
  /// -insideTolerance.
  double insideTolerance = 0.05;
  /// FSI: a triangle whose estimate has a barycentric coordinate below -maxExtrapolation, or whose
  /// angles change by less than minAngleChangeDeg across the neighbours, gives no estimate.
  double maxExtrapolation = 1.0;
  double minAngleChangeDeg = 0.02;
  /// SII: the radius is searched over the reference radii in this many steps, then refined.
  int radiusSteps = 110;
  int minTriangles = 3;
  /// SII fits three unknowns (two barycentric coordinates and the radius) where FSI fits two,
  /// and it takes only the features shared by nine views. With fewer triangles than this it
  /// gives no fit: on rendered images its estimates from 4 to 9 triangles were off by 3 to 12
  /// degrees (docs/look-then-move.md "Rendered").
  int minScaleInvariantTriangles = 10;
  /// SII: each triangle counts with the inverse variance of its current angles
  /// (`TriangleAngles::variance`: small triangles have noisy angles), times its Geman-McClure
  /// weight on the residual so scaled. false: every triangle counts the same, the thesis's.
  bool weightByAngleVariance = true;
  /// SII's angle over the radius; Exponential is the thesis's (docs/thesis-errata.md, eq. 6.12).
  RadiusModel radiusModel = RadiusModel::InverseRadius;
  /// SII's estimate counts only when its radius's standard error is below that of taking the
  /// nearest hemisphere (the reference radii's spacing / sqrt 12): else the angles barely change
  /// with the distance, and the fixed-scale fallback takes the view (false: the control).
  bool requireObservableRadius = true;
  /// SII: take the radius from the features' scale (ScaleRadius) where its standard error is
  /// below the angles' (false: the angles alone, the thesis's). Not for ORB features, whose
  /// scale is their pyramid level's.
  bool radiusFromFeatureScale = true;
  /// The three neighbours' smallest angle (a degenerate triple cannot span a region).
  double minNeighbourAngleDeg = 15.0;
  /// FSI/SII: the estimate must agree with the image rotations that the matched features'
  /// orientations measure against the `rotationViews` most similar reference views
  /// (image_rotation.h; views whose differences cohere less than minRotationCoherence do not
  /// count): RMS disagreement at most maxRotationResidualDeg. Otherwise the interpolation starts
  /// again from the similar direction whose own camera explains the rotations best, and the more
  /// consistent estimate counts. The current camera is taken to be upright like the reference
  /// views (the check is off when they are not). false: the interior angles alone, the thesis's.
  bool rotationConsistency = true;
  int rotationViews = 6;
  double maxRotationResidualDeg = 15.0;
  double minRotationCoherence = 0.5;
  /// SII: where its own fit's direction is less well determined than FSI's on the most similar
  /// hemisphere (directionStdErrorDeg), the direction is the two's inverse-variance weighted
  /// mean; the radius stays SII's. Where SII's is the better determined, FSI's (biased by the
  /// hemisphere's radius, which its standard error does not count) is left out. false: SII's
  /// own direction however loose.
  bool blendDirectionWithFsi = true;
  /// SII: when its nine views share too few features for a fit, take FSI's estimate on the
  /// most similar hemisphere rather than WANN's (false: WANN's, the thesis's SII alone).
  bool fixedScaleFallback = true;
};

/// The current image matched against every reference view.
struct CurrentMatches {
  std::vector<std::vector<vision::FeatureMatch>> matches;  ///< per reference view
  std::vector<double> similarity;                          ///< C_r per reference view
};

struct PoseEstimate {
  Viewpoint viewpoint;
  PoseMethod method = PoseMethod::Snn;
  /// FSI/SII: false when no interpolation was possible (too few common features or triangles);
  /// the estimate is then WANN's and `failure` says why.
  bool interpolated = false;
  std::array<int, 3> neighbours{-1, -1, -1};  ///< the final neighbour directions' views
  int triangles = 0;                          ///< feature triangles in the final fit
  int corrections = 0;                        ///< false-neighbour corrections taken
  bool clamped = false;  ///< the estimate fell outside its region and was moved onto it
  /// SII only: its nine views shared too few features and the estimate is FSI's on the most
  /// similar hemisphere (`failure` says why SII could not interpolate).
  bool fixedScale = false;
  /// SII's own fit: its radius's standard error (m; 0 for the other methods).
  double radiusStdError = 0.0;
  /// FSI/SII: the viewing direction's standard error, deg of arc, from the fit's covariance of
  /// the barycentric coordinates (0 when not interpolated).
  double directionStdErrorDeg = 0.0;
  /// FSI/SII: the RMS disagreement (deg) of the estimate's camera with the measured image
  /// rotations (0 without the check or without coherent views).
  double rotationResidualDeg = 0.0;
  /// The first neighbours' estimate contradicted the image rotations; this one started from the
  /// direction that explains them.
  bool rotationReseeded = false;
  /// SII: the direction is blended with FSI's, better determined than SII's own
  /// (blendDirectionWithFsi; the radius is SII's).
  bool directionBlended = false;
  std::string failure;
};

class PoseEstimator {
 public:
  /// `views` need capture poses (object frame, centre at the origin, z up) on hemispheres that
  /// share one grid of directions: every direction has one view on every radius. ViewGraphError
  /// otherwise (fewer than three views or directions, a view without pose, an incomplete grid).
  PoseEstimator(std::vector<ReferenceView> views, FeatureMatcher matcher,
                PoseEstimationSettings settings = {});

  CurrentMatches match(const ViewImage& current) const;
  PoseEstimate estimate(const ViewImage& current, PoseMethod method) const;
  /// With matches from match(current) and other settings (the bench's variants).
  PoseEstimate estimate(const ViewImage& current, const CurrentMatches& matches, PoseMethod method,
                        const PoseEstimationSettings& settings) const;

  const std::vector<ReferenceView>& views() const { return views_; }
  const std::vector<Viewpoint>& viewpoints() const { return viewpoints_; }
  const std::vector<double>& radii() const { return radii_; }
  const PoseEstimationSettings& settings() const { return settings_; }

 private:
  struct Neighbours {
    std::array<int, 3> directions{-1, -1, -1};
    ViewTriangle triangle;
  };
  Neighbours neighboursOf(const std::array<int, 3>& directions) const;
  std::vector<int> rankedDirections(const CurrentMatches& m) const;
  PoseEstimate nearest(const CurrentMatches& m, PoseMethod method) const;
  PoseEstimate interpolate(const ViewImage& current, const CurrentMatches& m, PoseMethod method,
                           const PoseEstimationSettings& s) const;
  /// The interpolation over the hemispheres `levels` from the neighbour directions `start`, with
  /// the false-neighbour correction; `fallback` (WANN's) when no fit is possible.
  PoseEstimate interpolateFrom(const ViewImage& current, const CurrentMatches& m, PoseMethod method,
                               const PoseEstimationSettings& s, const std::vector<int>& levels,
                               std::array<int, 3> start, const PoseEstimate& fallback) const;
  struct RotationEvidence {
    int view = -1;
    double deg = 0.0;
  };
  std::vector<RotationEvidence> rotationEvidence(const ViewImage& current, const CurrentMatches& m,
                                                 const PoseEstimationSettings& s) const;
  /// The RMS of measured less predicted rotation for a camera of rotation `r` (0 without views).
  double rotationResidualDeg(const std::vector<RotationEvidence>& evidence,
                             const Eigen::Matrix3d& r) const;
  /// Where the interpolation starts again when an estimate contradicts the rotations: nullopt
  /// when no three of the `ranked` directions around the best explaining one span a region.
  std::optional<std::array<int, 3>> rotationRestart(const std::vector<int>& ranked,
                                                    const std::vector<RotationEvidence>& evidence,
                                                    int level, double minNeighbourAngleDeg) const;

  std::vector<ReferenceView> views_;
  std::vector<Viewpoint> viewpoints_;
  FeatureMatcher matcher_;
  PoseEstimationSettings settings_;
  std::vector<double> radii_;                     ///< ascending
  std::vector<Eigen::Vector3d> directions_;       ///< unit
  std::vector<std::vector<int>> directionViews_;  ///< [direction][radius] -> view
  std::vector<int> viewDirection_, viewRadius_;
  bool uprightReferences_ = false;  ///< every reference camera upright (image_rotation.h)
};

}  // namespace visnav::viewgraph
