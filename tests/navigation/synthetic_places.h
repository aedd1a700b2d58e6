#pragma once
// Synthetic SIFT-like places for the localization unit tests: random float descriptors (no
// rendering), and "seeing a place again" = a share of its descriptors with noise plus foreign
// ones.

#include <opencv2/core.hpp>
#include <vector>

#include "visnav/navigation/place.h"
#include "visnav/store/map_records.h"

namespace synthetic {

using namespace visnav;

inline vision::FeatureSet randomFeatures(int count, cv::RNG& rng) {
  vision::FeatureSet f;
  f.kind = vision::ExtractorKind::Sift;
  f.features.resize(static_cast<std::size_t>(count));
  for (auto& a : f.features) a = {rng.uniform(0.f, 640.f), rng.uniform(0.f, 640.f), 0.f, 2.f};
  f.descriptors.create(count, 128, CV_32F);
  rng.fill(f.descriptors, cv::RNG::UNIFORM, 0.0, 100.0);
  return f;
}

/// `share` of `place`'s descriptors (noise sigma 3) plus foreign random ones, `count` in all.
inline vision::FeatureSet seenAgain(const vision::FeatureSet& place, double share, int count,
                                    cv::RNG& rng) {
  const int own = static_cast<int>(share * count + 0.5);
  std::vector<int> idx;
  for (int i = 0; i < own; ++i) idx.push_back(i % static_cast<int>(place.size()));
  vision::FeatureSet out = place.subset(idx);
  cv::Mat noise(out.descriptors.size(), CV_32F);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 3.0);
  out.descriptors += noise;
  if (count > own) {
    const auto foreign = randomFeatures(count - own, rng);
    out.features.insert(out.features.end(), foreign.features.begin(), foreign.features.end());
    cv::vconcat(out.descriptors, foreign.descriptors, out.descriptors);
  }
  return out;
}

/// Nodes 1..n, chain edges i -> i+1 (ids 100 + i).
inline store::MapGraph chain(int n) {
  store::MapGraph g;
  g.map = {1, "chain", {}, {}};
  for (int i = 1; i <= n; ++i)
    g.nodes.push_back({i, 1, store::NodeType::Corridor, "n" + std::to_string(i), {}, {}});
  for (int i = 1; i < n; ++i)
    g.edges.push_back({100 + i, 1, i, i + 1, store::EdgeType::Corridor, {}, {}, 1.0, {}});
  return g;
}

inline std::vector<navigation::Place> places(int n, int features, cv::RNG& rng) {
  std::vector<navigation::Place> out;
  for (int i = 1; i <= n; ++i)
    out.push_back({i, {{store::CameraKind::Omni, 0, 0, randomFeatures(features, rng)}}});
  return out;
}

}  // namespace synthetic
