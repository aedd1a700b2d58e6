#include "visnav/vision/orientation_change.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace visnav::vision {

double wrapDegrees(double deg) {
  if (!std::isfinite(deg)) return 0.0;
  double a = std::fmod(deg, 360.0);
  if (a <= -180.0) a += 360.0;
  if (a > 180.0) a -= 360.0;
  return a;
}

std::vector<double> orientationChanges(const FeatureSet& query, const FeatureSet& train,
                                       const std::vector<FeatureMatch>& matches) {
  std::vector<double> out;
  out.reserve(matches.size());
  for (const auto& m : matches)
    out.push_back(wrapDegrees(double(query.features.at(std::size_t(m.query)).phi) -
                              double(train.features.at(std::size_t(m.train)).phi)));
  return out;
}

std::optional<CircularMean> circularMean(const std::vector<double>& deg) {
  if (deg.empty()) return std::nullopt;
  constexpr double k = std::numbers::pi / 180.0;
  double s = 0, c = 0;
  for (double a : deg) {
    s += std::sin(a * k);
    c += std::cos(a * k);
  }
  const double n = double(deg.size());
  if (std::hypot(s, c) < 1e-9 * n) return std::nullopt;
  return CircularMean{wrapDegrees(std::atan2(s, c) / k), std::hypot(s, c) / n};
}

std::optional<double> circularMeanDegrees(const std::vector<double>& deg) {
  const auto m = circularMean(deg);
  if (!m) return std::nullopt;
  return m->deg;
}

std::optional<double> circularMedianDegrees(const std::vector<double>& deg) {
  if (deg.empty()) return std::nullopt;
  // O(n log n): around the circular mean the wrapped deviations are a linear set whose median
  // minimises the summed absolute deviation; fall back to the first sample if the mean is
  // undefined. Exact for distributions concentrated in less than a half circle.
  const double centre = circularMeanDegrees(deg).value_or(deg.front());
  std::vector<double> dev;
  dev.reserve(deg.size());
  for (double a : deg) dev.push_back(wrapDegrees(a - centre));
  const auto mid = dev.begin() + std::ptrdiff_t(dev.size() / 2);
  std::nth_element(dev.begin(), mid, dev.end());
  double med = *mid;
  if (dev.size() % 2 == 0) {
    const double lower = *std::max_element(dev.begin(), mid);
    med = 0.5 * (med + lower);
  }
  return wrapDegrees(centre + med);
}

}  // namespace visnav::vision
