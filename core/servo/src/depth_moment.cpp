#include "visnav/servo/depth_moment.h"

namespace visnav::servo {

std::optional<double> meanScale(const std::vector<double>& sigma) {
  if (sigma.empty()) return std::nullopt;
  double s = 0;
  for (double x : sigma) s += x;  // eq. 5.6
  return s / double(sigma.size());
}

std::optional<double> meanPairDistance(const std::vector<Eigen::Vector2d>& points) {
  const std::size_t n = points.size();
  if (n < 2) return std::nullopt;
  double s = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) s += (points[j] - points[i]).norm();
  return s / (0.5 * double(n) * double(n - 1));  // eq. 5.7
}

}  // namespace visnav::servo
