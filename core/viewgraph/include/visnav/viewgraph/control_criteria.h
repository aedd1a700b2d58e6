#pragma once
// The control criteria of a (current, reference) pair (sec. 6.2.1), the inputs of the cost model:
//
//   f(I): the six moment errors |Delta f_i| of the matched subset (servo/generic_moments.h),
//         each normalised to [0, 1] by its range over the training set;
//         their sum, the normalised summed error (eq. 6.1);
//   c(I): C_n (eq. 6.2), the entropies E_u, E_v (eq. 6.3, 6.4), the centroid deviation |u|, |v|
//         (eq. 6.5) and the spreads sigma_u, sigma_v (eq. 6.6) of the matched features in the
//         current image, as vision/view_criteria.h normalises them (one implementation with
//         Teach-in's waypoint quality).

#include <array>
#include <string>
#include <vector>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/servo/generic_moments.h"
#include "visnav/viewgraph/view_image.h"
#include "visnav/vision/view_criteria.h"

namespace visnav::viewgraph {

/// The range of each |Delta f_i| over the training set (eq. 6.1's "maximum range"); stored with
/// the cost model. A range of 0 leaves that error at 0.
struct ErrorRanges {
  std::array<double, 6> max{};
  /// Grow the ranges to cover `errors`.
  void include(const servo::DofArray& errors);
};

struct ControlCriteria {
  bool valid = false;        ///< the moments could be computed (enough matches, non-degenerate)
  std::string reason;        ///< why not valid
  servo::DofArray errors{};  ///< signed moment errors
  std::array<double, 6> normalisedErrors{};  ///< |Delta f_i| / range_i, clamped to [0, 1]
  double summedError = 0.0;                  ///< eq. 6.1
  vision::CorrespondenceCriteria pair;       ///< n, C_n and the distribution criteria
};

/// Criteria of the pair: `matches` pair current (query) with reference (train).
ControlCriteria controlCriteria(const ViewImage& current, const ViewImage& reference,
                                const std::vector<vision::FeatureMatch>& matches,
                                const geometry::CameraIntrinsics& camera,
                                const servo::GenericMomentsSettings& moments,
                                const ErrorRanges& ranges,
                                const vision::CorrespondenceLimits& limits = {});

/// Normalise the errors of `c` again with other ranges (training computes the ranges after the
/// samples).
void renormalise(ControlCriteria& c, const ErrorRanges& ranges);

/// Every |Delta f_i| within its range: the pair lies inside what the cost model was trained on
/// (beyond it eq. 6.1 clamps and the prediction is an extrapolation).
bool withinRanges(const ControlCriteria& c, const ErrorRanges& ranges);

/// The network's inputs: f(I) (6 values), then, with `withCriteria`, c(I) = [C_n, E_u, E_v,
/// |u|, |v|, sigma_u, sigma_v] (7 more), in that order.
std::vector<float> networkInputs(const ControlCriteria& c, bool withCriteria);
std::vector<std::string> networkInputNames(bool withCriteria);
inline constexpr int kErrorInputs = 6;
inline constexpr int kCriteriaInputs = 7;

}  // namespace visnav::viewgraph
