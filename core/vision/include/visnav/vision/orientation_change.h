#pragma once
// Orientation change between matched augmented features and circular statistics over it.
// Replaces the plain mean of eq. 5.1, which wraps at +-180 deg (docs/thesis-errata.md).

#include <optional>
#include <vector>

#include "visnav/vision/augmented_feature.h"
#include "visnav/vision/matcher.h"

namespace visnav::vision {

/// An angle in degrees wrapped to (-180, 180].
double wrapDegrees(double deg);

/// Per-match orientation change phi_query - phi_train in degrees, wrapped to (-180, 180]
/// (eq. 5.1 fixed: per-match differences). phi is OpenCV's clockwise-positive angle, so a
/// camera rotation of +gamma about its optical axis (from its x towards its y axis) turns the
/// image content by -gamma and every change is about -gamma (docs/perception.md).
std::vector<double> orientationChanges(const FeatureSet& query, const FeatureSet& train,
                                       const std::vector<FeatureMatch>& matches);

/// The circular mean of a set of angles and how closely they gather round it.
struct CircularMean {
  double deg = 0.0;              ///< wrapped to (-180, 180]
  double resultantLength = 0.0;  ///< the mean resultant length, 0 (spread evenly) .. 1 (all equal)
};

/// Circular mean of angles in degrees; nullopt for an empty input or when the angles cancel
/// (resultant length below 1e-9): never NaN.
std::optional<CircularMean> circularMean(const std::vector<double>& deg);

/// circularMean's angle alone.
std::optional<double> circularMeanDegrees(const std::vector<double>& deg);

/// Circular median in degrees: the sample angle minimising the summed absolute wrapped
/// deviation (robust to outliers); nullopt for an empty input.
std::optional<double> circularMedianDegrees(const std::vector<double>& deg);

}  // namespace visnav::vision
