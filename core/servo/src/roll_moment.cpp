#include "visnav/servo/roll_moment.h"

#include <numbers>

#include "visnav/vision/orientation_change.h"

namespace visnav::servo {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

std::optional<double> rollError(const std::vector<double>& orientationChangeDeg,
                                RollAverage average) {
  // eq. 5.1 (errata): circular statistics of the per-match changes; the change is -gamma.
  const auto change = average == RollAverage::CircularMean
                          ? vision::circularMeanDegrees(orientationChangeDeg)
                          : vision::circularMedianDegrees(orientationChangeDeg);
  if (!change) return std::nullopt;
  return -*change * kDeg;
}

double literalRollError(const std::vector<double>& currentPhiDeg,
                        const std::vector<double>& referencePhiDeg) {
  // eq. 5.1 literally: f_gamma = (1/n) sum phi_i.
  const auto mean = [](const std::vector<double>& a) {
    double s = 0;
    for (double x : a) s += x;
    return a.empty() ? 0.0 : s / double(a.size());
  };
  // Orientations turn by -gamma, so Delta f_gamma = f_ref - f estimates +gamma.
  return (mean(referencePhiDeg) - mean(currentPhiDeg)) * kDeg;
}

std::vector<Eigen::Vector2d> backRotate(const std::vector<Eigen::Vector2d>& points,
                                        double deltaFGamma) {
  // eq. 5.2
  const double c = std::cos(deltaFGamma), s = std::sin(deltaFGamma);
  std::vector<Eigen::Vector2d> out;
  out.reserve(points.size());
  for (const auto& p : points) out.emplace_back(c * p.x() - s * p.y(), s * p.x() + c * p.y());
  return out;
}

}  // namespace visnav::servo
