#include "visnav/servo/matched_pairs.h"

#include <cmath>

#include "visnav/vision/orientation_change.h"

namespace visnav::servo {

MatchedPairs matchedPairs(const vision::FeatureSet& current, const vision::FeatureSet& reference,
                          const std::vector<vision::FeatureMatch>& matches,
                          const geometry::CameraIntrinsics& camera) {
  std::vector<vision::FeatureMatch> usable;
  usable.reserve(matches.size());
  const auto finite = [](const vision::AugmentedFeature& f) {
    return std::isfinite(f.u) && std::isfinite(f.v) && std::isfinite(f.phi) &&
           std::isfinite(f.sigma) && f.sigma > 0.f;
  };
  for (const auto& m : matches) {
    if (m.query < 0 || m.train < 0 || std::size_t(m.query) >= current.size() ||
        std::size_t(m.train) >= reference.size())
      continue;
    if (!finite(current.features[std::size_t(m.query)]) ||
        !finite(reference.features[std::size_t(m.train)]))
      continue;
    usable.push_back(m);
  }
  MatchedPairs p;
  p.orientationChangeDeg = vision::orientationChanges(current, reference, usable);
  const Eigen::Vector2d c(camera.cx, camera.cy);
  for (const auto& m : usable) {
    const auto& a = current.features[std::size_t(m.query)];
    const auto& b = reference.features[std::size_t(m.train)];
    p.current.push_back(Eigen::Vector2d(a.u, a.v) - c);
    p.reference.push_back(Eigen::Vector2d(b.u, b.v) - c);
    p.currentSigma.push_back(a.sigma);
    p.referenceSigma.push_back(b.sigma);
  }
  return p;
}

}  // namespace visnav::servo
