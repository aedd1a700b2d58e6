#include "visnav/navigation/localization_status.h"

#include <cmath>

namespace visnav::navigation {

std::string LocalizationStatus::describe() const {
  switch (state) {
    case LocalizationState::AtNode:
      return "at node " + std::to_string(node);
    case LocalizationState::OnEdge: {
      std::string s = "on edge " + std::to_string(edgeFrom) + "->" + std::to_string(edgeTo);
      if (progress)
        s += " (" + std::to_string(static_cast<int>(std::lround(*progress * 100))) + " %)";
      return s;
    }
    case LocalizationState::Lost:
      break;
  }
  return "LOST";
}

double LocalizationStatus::activation(std::int64_t nodeId) const {
  for (const auto& c : candidates)
    if (c.nodeId == nodeId) return c.similarity;
  return 0.0;
}

std::string_view toString(LocalizationState state) {
  switch (state) {
    case LocalizationState::AtNode:
      return "at_node";
    case LocalizationState::OnEdge:
      return "on_edge";
    case LocalizationState::Lost:
      break;
  }
  return "lost";
}

std::string_view toString(LocalizationMode mode) {
  return mode == LocalizationMode::Global ? "global" : "continuing";
}

}  // namespace visnav::navigation
