#pragma once
// The view graph of an object reference-view set (global servoing, issue 8; schema 5), stored
// with the map: each object view's capture pose (object frame) and, for simulated views, its
// feature labels; the graph's edges (views sharing features, with the cost model's predicted
// cost); the cost model itself as text with its goal view; in simulation, where the workcell
// stands (schema 7). The store does not interpret the
// model or the labels. Saving replaces the object set's whole graph in one transaction.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace visnav::store {

class Database;

struct ObjectViewRecord {
  std::int64_t viewId = 0;
  std::string name;  ///< e.g. "60/160" (latitude / longitude of a globe view)
  /// Object-to-camera pose at capture, the 3 x 4 matrix [R | t] row by row (m).
  std::array<double, 12> pose{};
  std::vector<std::int32_t> labels;  ///< per feature, the scene's id (empty: none)
};

struct ViewGraphEdgeRecord {
  std::int64_t fromView = 0, toView = 0;
  int shared = 0;     ///< features the two views share
  double cost = 0.0;  ///< predicted iterations from `fromView` to `toView`
  bool operator==(const ViewGraphEdgeRecord&) const = default;
};

/// Simulation only (schema 7): the robot's true pose in the world when the set's views were
/// captured with its arm, thesis frame [x, z, theta] in metres and radians (docs/frames.md). The
/// simulated workcell stands relative to it; no controller reads it.
struct WorkcellPlacement {
  double x = 0.0, z = 0.0, theta = 0.0;
  bool operator==(const WorkcellPlacement&) const = default;
};

struct ViewGraphRecord {
  std::int64_t objectSetId = 0;
  std::vector<ObjectViewRecord> views;  ///< every view of the set, by view id
  std::vector<ViewGraphEdgeRecord> edges;
  std::string costModel;  ///< the model as text (viewgraph::CostModel::serialize); may be empty
  std::optional<std::int64_t> goalView;
  std::optional<WorkcellPlacement> workcell;
};

class ViewGraphRepository {
 public:
  explicit ViewGraphRepository(Database& db) : db_(db) {}

  /// Replaces the set's poses, edges and model. StoreError naming the field, nothing written,
  /// when a view or an edge's end is not a view of the set, a pose or cost is not finite, a cost
  /// is negative, the goal is not one of the set's views, or the workcell placement is not finite.
  void save(const ViewGraphRecord& graph);
  /// The set's graph; nullopt when nothing was saved for it. StoreError when the set does not
  /// exist or a stored pose is not 12 numbers.
  std::optional<ViewGraphRecord> load(std::int64_t objectSetId) const;

 private:
  Database& db_;
};

}  // namespace visnav::store
