#include "visnav/vision/matcher.h"

#include <limits>
#include <opencv2/features2d.hpp>

#include "visnav/vision/vision_error.h"

namespace visnav::vision {

namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();

int normFor(ExtractorKind kind) {
  return isBinaryDescriptor(kind) ? cv::NORM_HAMMING : cv::NORM_L2;
}
}  // namespace

std::vector<FeatureMatch> Matcher::match(const FeatureSet& query, const FeatureSet& train) const {
  if (query.kind != train.kind)
    throw VisionError("Matcher: cannot match " + toString(query.kind) + " features against " +
                      toString(train.kind) + " features");
  std::vector<FeatureMatch> out;
  if (query.empty() || train.empty() || query.descriptors.empty() || train.descriptors.empty())
    return out;
  cv::BFMatcher bf(normFor(query.kind), false);
  std::vector<std::vector<cv::DMatch>> knn;
  bf.knnMatch(query.descriptors, train.descriptors, knn, 2);
  std::vector<int> backBest;
  if (settings_.crossCheck) {
    std::vector<cv::DMatch> back;
    bf.match(train.descriptors, query.descriptors, back);
    backBest.assign(train.size(), -1);
    for (const auto& m : back) backBest[static_cast<std::size_t>(m.queryIdx)] = m.trainIdx;
  }
  for (const auto& k : knn) {
    if (k.empty()) continue;
    FeatureMatch m{k[0].queryIdx, k[0].trainIdx, k[0].distance,
                   k.size() > 1 ? k[1].distance : kInf};
    if (settings_.ratio < 1.0 && !(m.distance < settings_.ratio * m.secondDistance)) continue;
    if (settings_.crossCheck && backBest[static_cast<std::size_t>(m.train)] != m.query) continue;
    out.push_back(m);
  }
  return out;
}

std::vector<float> nearestOtherDistances(const FeatureSet& set) {
  std::vector<float> out(set.size(), kInf);
  if (set.size() < 2 || set.descriptors.empty()) return out;
  cv::BFMatcher bf(normFor(set.kind), false);
  std::vector<std::vector<cv::DMatch>> knn;
  bf.knnMatch(set.descriptors, set.descriptors, knn, 3);
  for (const auto& k : knn) {
    for (const auto& m : k) {
      if (m.trainIdx == m.queryIdx) continue;  // itself (distance 0)
      out[static_cast<std::size_t>(m.queryIdx)] = m.distance;
      break;
    }
  }
  return out;
}

}  // namespace visnav::vision
