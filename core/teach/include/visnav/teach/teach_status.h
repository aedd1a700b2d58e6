#pragma once
// What teach mode publishes: TeachSession puts a TeachStatus into CycleContext::products under
// key "teach" (kTeachProductKey) whenever it changes; it reaches Telemetry::products.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "visnav/hardware/clock.h"
#include "visnav/store/map_records.h"
#include "visnav/store/waypoint_capture.h"
#include "visnav/teach/waypoint_quality.h"

namespace visnav::teach {

inline constexpr const char* kTeachProductKey = "teach";

/// How one capture request ended.
struct CaptureOutcome {
  std::uint64_t requestId = 0;
  bool ok = false;
  /// The writer's verdict when the capture reached it; nullopt when teach mode refused it first
  /// (not teaching, no image yet, feature extraction failed).
  std::optional<store::CaptureStatus> status;
  std::string error;  ///< empty when ok
  std::int64_t nodeId = 0;
  std::int64_t edgeId = 0;  ///< 0: no edge (first waypoint)
  std::string name;
  store::NodeType nodeType = store::NodeType::Corridor;
  std::optional<store::EdgeType> edgeType;
  WaypointQuality quality;  ///< of the captured views
  double extractMs = 0.0;   ///< feature extraction on the teach worker
  double commitMs = 0.0;    ///< the writer's transaction
};

/// A waypoint captured in this teaching session.
struct CapturedWaypoint {
  std::int64_t nodeId = 0;
  std::string name;
  store::NodeType type = store::NodeType::Corridor;
  store::OdometryPose pose;
  std::int64_t edgeId = 0;
  std::optional<store::EdgeType> edgeType;
  std::vector<std::string> warnings;  ///< the quality warnings at capture
};

struct TeachStatus {
  bool teaching = false;
  std::int64_t mapId = 0;
  std::string mapName;
  /// The node the next capture's edge starts at (0: none, the next waypoint has no edge).
  std::int64_t lastNodeId = 0;
  std::string lastNodeName;
  std::optional<store::NodeType> lastNodeType;
  /// Live quality of the current camera views (updated at TeachSettings::qualityPeriod).
  std::optional<WaypointQuality> live;
  hardware::Time liveTime{0};         ///< engine time of the frames `live` was computed from
  std::vector<std::string> warnings;  ///< live->warnings()
  std::optional<CaptureOutcome> lastCapture;
  std::vector<CapturedWaypoint> captured;  ///< this session, in capture order
  std::size_t capturesPending = 0;         ///< requested, not finished yet
  std::uint64_t revision = 0;              ///< grows with every change
};

}  // namespace visnav::teach
