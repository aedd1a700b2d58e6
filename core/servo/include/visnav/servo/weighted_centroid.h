#pragma once
// f_x, f_y as weighted centroids of the matched features (eq. 5.10) with dynamic weights that
// decouple them from T_z (4 DOF, eq. 5.11-5.14) and also from the rotation about the other
// image axis (6 DOF, eq. 5.17-5.19); the conventional centroid (eq. 5.8) is the negative control.

#include <vector>

namespace visnav::servo {

enum class CentroidWeights {
  Conventional,   ///< w_i = 1/n (eq. 5.8)
  Decoupled4Dof,  ///< sum w_i a_i = 0 (eq. 5.11-5.14)
  Decoupled6Dof,  ///< sum w_i a_i = 0 and sum w_i u_i v_i = 0 (eq. 5.17-5.19)
};

enum class WeightNormalisation {
  /// sum w_i = 1 (docs/thesis-errata.md, eq. 5.16): the centroid's sensitivity to its own
  /// translation is f/z whatever the number of matches n, so the loop gain does not depend on n.
  UnitSum,
  /// eq. 5.16 literally, w_i * (1/n) sum |w_k|: scales the gain by about 1/n (negative control).
  ThesisLiteral,
};

struct CentroidWeightResult {
  std::vector<double> w;
  /// The constraints leave almost nothing of the centroid (weight sum below 0.05, e.g. every
  /// point on one side of the image with little spread): the weights fell back to 1/n.
  bool degenerate = false;
};

/// Weights for the centroid along one image axis. `a` is the coordinate along that axis
/// (u_i for f_x, v_i for f_y, centred pixels, current image after back-rotation) and `uv` the
/// products u_i v_i (used by the 6-DOF weights only).
CentroidWeightResult centroidWeights(
    const std::vector<double>& a, const std::vector<double>& uv, CentroidWeights kind,
    WeightNormalisation normalisation = WeightNormalisation::UnitSum);

}  // namespace visnav::servo
