#include "visnav/viewgraph/view_image.h"

#include <algorithm>
#include <opencv2/calib3d.hpp>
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

FeatureMatcher verifiedDescriptorMatcher(vision::MatcherSettings settings,
                                         MatchVerification verification) {
  return [matcher = vision::Matcher(settings), verification](const ViewImage& current,
                                                             const ViewImage& reference) {
    auto m = matcher.match(current.features, reference.features);
    if (int(m.size()) < std::max(8, verification.minInliers)) return decltype(m){};
    std::vector<cv::Point2f> a, b;
    a.reserve(m.size()), b.reserve(m.size());
    for (const auto& x : m) {
      a.push_back(current.features.features[std::size_t(x.query)].point());
      b.push_back(reference.features.features[std::size_t(x.train)].point());
    }
    std::vector<unsigned char> inlier;
    const cv::Mat f =
        cv::findFundamentalMat(a, b, cv::FM_RANSAC, verification.thresholdPx, 0.99, inlier);
    if (f.empty() || inlier.size() != m.size()) return decltype(m){};
    decltype(m) kept;
    for (std::size_t i = 0; i < m.size(); ++i)
      if (inlier[i]) kept.push_back(m[i]);
    if (int(kept.size()) < verification.minInliers ||
        double(kept.size()) < verification.minInlierShare * double(m.size()))
      kept.clear();
    return kept;
  };
}

}  // namespace visnav::viewgraph
