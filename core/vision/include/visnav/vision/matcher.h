#pragma once
// Descriptor matching with Lowe's ratio test and optional cross-check (sec. 2.2): brute force,
// L2 for SIFT, Hamming for the binary ORB/AKAZE descriptors.

#include <vector>

#include "visnav/vision/augmented_feature.h"

namespace visnav::vision {

/// Correspondence between features[query] of the first set and features[train] of the second.
struct FeatureMatch {
  int query = -1;
  int train = -1;
  float distance = 0.f;        ///< descriptor distance of the best candidate
  float secondDistance = 0.f;  ///< of the second best (infinity when there was none)
};

struct MatcherSettings {
  /// Lowe ratio: keep a match when best < ratio * second best (thesis: "relative rather than
  /// absolute similarity"). 1 disables the test.
  double ratio = 0.8;
  /// Keep only matches that are also the best match in the other direction.
  bool crossCheck = false;
};

class Matcher {
 public:
  explicit Matcher(MatcherSettings settings = {}) : settings_(settings) {}
  const MatcherSettings& settings() const { return settings_; }

  /// Matches of `query` against `train`, one per query feature at most, sorted by query index.
  /// Both sets must come from the same extractor kind (VisionError otherwise); an empty set
  /// gives no matches.
  std::vector<FeatureMatch> match(const FeatureSet& query, const FeatureSet& train) const;

 private:
  MatcherSettings settings_;
};

/// For every feature of `set`, the descriptor distance to the nearest OTHER feature of the same
/// set (infinity for a set of one). Stage 1 of the reference-feature selection uses it.
std::vector<float> nearestOtherDistances(const FeatureSet& set);

}  // namespace visnav::vision
