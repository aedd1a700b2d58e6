#pragma once
// What localization reports each time it runs: at a node, on an edge (with progress when the
// views allow), or LOST; plus the activation of the candidates it compared (fig. 3.3 b-d) for
// the map view. Immutable once published (telemetry key "localization").

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "visnav/navigation/recognition_rule.h"

namespace visnav::navigation {

enum class LocalizationState { Lost, AtNode, OnEdge };
/// Global: compared through the index against every node; Continuing: against the last node
/// and its ten topological neighbours.
enum class LocalizationMode { Global, Continuing };

struct LocalizationStatus {
  LocalizationState state = LocalizationState::Lost;
  LocalizationMode mode = LocalizationMode::Global;
  std::int64_t node = 0;      ///< AtNode: the recognised node
  std::int64_t edgeFrom = 0;  ///< OnEdge: the last recognised node
  std::int64_t edgeTo = 0;    ///< OnEdge: the successor the view resembles most
  /// OnEdge: s_to / (s_from + s_to) in [0, 1], nullopt when neither view has enough evidence.
  std::optional<double> progress;
  double similarity = 0.0;             ///< of the best candidate
  std::vector<Activation> candidates;  ///< every compared node, most similar first
  int currentFeatures = 0;
  /// AtNode, when the localizer knows the omni camera: the robot's heading relative to the
  /// node's taught omni view (rad, + left; omni_heading.h), nullopt when too few matches agree.
  std::optional<double> headingToNode;
  double elapsedMs = 0.0;      ///< time of this localization step
  std::uint64_t sequence = 0;  ///< counts localization steps

  /// "at node 4", "on edge 4->5 (40 %)", "on edge 4->5", "LOST".
  std::string describe() const;
  /// Activation of `nodeId` in this step (0 when it was not compared).
  double activation(std::int64_t nodeId) const;
};

std::string_view toString(LocalizationState state);
std::string_view toString(LocalizationMode mode);

}  // namespace visnav::navigation
