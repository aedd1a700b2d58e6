#include "visnav/viewgraph/view_image.h"

#include <unordered_map>

namespace visnav::viewgraph {

FeatureMatcher labelMatcher() {
  return [](const ViewImage& current, const ViewImage& reference) {
    std::vector<vision::FeatureMatch> m;
    if (current.labels.size() != current.features.size() ||
        reference.labels.size() != reference.features.size())
      return m;
    std::unordered_map<int, int> byLabel;
    byLabel.reserve(reference.labels.size());
    for (std::size_t i = 0; i < reference.labels.size(); ++i)
      byLabel.emplace(reference.labels[i], int(i));
    for (std::size_t i = 0; i < current.labels.size(); ++i) {
      const auto it = byLabel.find(current.labels[i]);
      if (it != byLabel.end()) m.push_back({int(i), it->second, 0.f, 1.f});
    }
    return m;
  };
}

FeatureMatcher descriptorMatcher(vision::MatcherSettings settings) {
  return
      [matcher = vision::Matcher(settings)](const ViewImage& current, const ViewImage& reference) {
        return matcher.match(current.features, reference.features);
      };
}

}  // namespace visnav::viewgraph
