#include "visnav/navigation/recognition_rule.h"

namespace visnav::navigation {

std::optional<std::int64_t> recognise(const std::vector<Activation>& candidates,
                                      const RecognitionThresholds& t) {
  const Activation* best = nullptr;
  const Activation* second = nullptr;
  for (const auto& c : candidates) {
    if (!best || c.similarity > best->similarity ||
        (c.similarity == best->similarity && c.nodeId < best->nodeId)) {
      second = best;
      best = &c;
    } else if (!second || c.similarity > second->similarity) {
      second = &c;
    }
  }
  if (!best) return std::nullopt;
  // sec. 3.1: >= 20 % recognises the most similar node
  if (best->similarity >= t.recognised) return best->nodeId;
  if (best->similarity < t.ambiguous) return std::nullopt;
  // 10-20 %: only if at least twice as similar as the second best
  const double runnerUp = second ? second->similarity : 0.0;
  if (best->similarity >= t.dominance * runnerUp) return best->nodeId;
  return std::nullopt;
}

}  // namespace visnav::navigation
