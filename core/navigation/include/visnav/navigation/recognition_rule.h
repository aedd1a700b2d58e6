#pragma once
// When a node counts as recognised (sec. 3.1): at least 20 % of the current view's features
// agree with the node's view; between 10 % and 20 % only if the best node is at least twice as
// similar as the second best. Several nodes above 20 %: the most similar one.

#include <cstdint>
#include <optional>
#include <vector>

namespace visnav::navigation {

struct RecognitionThresholds {
  double recognised = 0.20;  ///< similarity that recognises a node on its own
  double ambiguous = 0.10;   ///< lower bound of the band that needs dominance
  double dominance = 2.0;    ///< best / second best required inside the band
};

struct Activation {
  std::int64_t nodeId = 0;
  double similarity = 0.0;
};

/// The recognised node among `candidates` (any order), or nullopt.
std::optional<std::int64_t> recognise(const std::vector<Activation>& candidates,
                                      const RecognitionThresholds& thresholds = {});

}  // namespace visnav::navigation
