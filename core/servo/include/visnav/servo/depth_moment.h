#pragma once
// f_z, the moment for the translation along the optical axis: the mean scale of the augmented
// features (eq. 5.6, preferred: invariant to the perspective distortion of tilts) or the mean
// distance between point features f_zd (eq. 5.7). Both are proportional to 1/z (fig. 5.2).

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace visnav::servo {

enum class DepthMoment { MeanScale, MeanDistance };

/// eq. 5.6: f_z = (1/n) sum sigma_i; nullopt for no features.
std::optional<double> meanScale(const std::vector<double>& sigma);

/// eq. 5.7: f_zd = sum_{i<j} ||p_j - p_i|| / (n (n - 1) / 2); nullopt for fewer than 2 points.
std::optional<double> meanPairDistance(const std::vector<Eigen::Vector2d>& points);

}  // namespace visnav::servo
