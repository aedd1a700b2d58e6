#include "visnav/viewgraph/scale_radius.h"

#include <algorithm>
#include <cmath>

namespace visnav::viewgraph {

ScaleRadius scaleRadius(const ViewImage& current, const std::vector<const ViewImage*>& refs,
                        const std::vector<const std::vector<vision::FeatureMatch>*>& matches,
                        const std::vector<double>& radii) {
  ScaleRadius out;
  const std::size_t nr = radii.size(), n = current.features.size();
  if (nr < 2 || refs.size() % nr != 0 || matches.size() != refs.size()) return out;
  // ORB's keypoint size is its pyramid level's: sigma comes in steps of 1.2, and the MAD of
  // such steps misstates the median's error (docs/look-then-move.md "Rendered").
  if (current.features.kind == vision::ExtractorKind::Orb) return out;
  std::vector<double> estimates;
  std::vector<int> train(nr * n);
  for (std::size_t j = 0; j < refs.size() / nr; ++j) {
    std::fill(train.begin(), train.end(), -1);
    for (std::size_t k = 0; k < nr; ++k)
      for (const auto& m : *matches[j * nr + k])
        if (m.query >= 0 && std::size_t(m.query) < n && m.train >= 0 &&
            std::size_t(m.train) < refs[j * nr + k]->features.size())
          train[k * n + std::size_t(m.query)] = m.train;
    for (std::size_t q = 0; q < n; ++q) {
      double sr = 0, sy = 0, srr = 0, sry = 0;
      bool all = current.features.features[q].sigma > 0;
      for (std::size_t k = 0; k < nr && all; ++k) {
        const int t = train[k * n + q];
        const double sigma =
            t < 0 ? 0.0 : refs[j * nr + k]->features.features[std::size_t(t)].sigma;
        all = sigma > 0;
        const double y = all ? 1.0 / sigma : 0.0;  // 1 / sigma = (r - z) / c
        sr += radii[k], sy += y, srr += radii[k] * radii[k], sry += radii[k] * y;
      }
      if (!all) continue;
      const double k = double(nr), b = (k * sry - sr * sy) / (k * srr - sr * sr);
      const double a = (sy - b * sr) / k;
      if (!(b > 0)) continue;  // a point that does not shrink with the distance
      estimates.push_back((1.0 / current.features.features[q].sigma - a) / b);
    }
  }
  out.features = int(estimates.size());
  if (estimates.size() < 3) return out;
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  out.radius = median(estimates);
  std::vector<double> deviation;
  for (const double e : estimates) deviation.push_back(std::abs(e - out.radius));
  out.stdError = 1.4826 * median(deviation) / std::sqrt(double(estimates.size()));
  out.ok = std::isfinite(out.radius) && out.stdError > 0;
  return out;
}

}  // namespace visnav::viewgraph
