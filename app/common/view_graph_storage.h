#pragma once
// A global-servoing view graph stored with the map (issue 8 item 1, docs/viewgraph.md): the
// reference views as an object reference-view set (features, camera, capture pose, the
// simulated views' labels), the graph's edges with their predicted costs and the cost model with
// its goal, in one transaction (store::ViewGraphRepository). Loading gives back the same graph:
// planning and switching on it give the same numbers as on the graph it was saved from.

#include <cstdint>
#include <optional>
#include <string>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/geometry/robot_pose.h"
#include "visnav/store/database.h"
#include "visnav/viewgraph/cost_model.h"
#include "visnav/viewgraph/reference_view_graph.h"

namespace visnav::app {

struct StoredViewGraph {
  std::int64_t objectSetId = 0;
  geometry::CameraIntrinsics camera;
  viewgraph::ReferenceViewGraph graph;
  viewgraph::CostModel model;  ///< untrained when none was stored
  int goal = -1;               ///< index into graph.views(); -1 when none was stored
};

/// Stores `graph` (every view needs its capture pose) as a new object set `name` of map `mapId`
/// (0: not tied to a map), with `workcell` (simulation: where the workcell stands, schema 7),
/// and returns its id. Nothing is written when anything is refused
/// (store::StoreError or viewgraph::ViewGraphError naming the view or field).
std::int64_t saveViewGraph(store::Database& db, std::int64_t mapId, const std::string& name,
                           const viewgraph::ReferenceViewGraph& graph,
                           const viewgraph::CostModel& model, int goal,
                           const geometry::CameraIntrinsics& camera,
                           const std::optional<geometry::RobotPose>& workcell = std::nullopt);

/// The graph stored as object set `objectSetId`. store::StoreError when the set has no stored
/// graph, a view has no pose, or its feature blob is damaged.
StoredViewGraph loadViewGraph(store::Database& db, std::int64_t objectSetId);

}  // namespace visnav::app
