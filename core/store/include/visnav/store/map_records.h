#pragma once
// Plain records of the topological map (schema 2): maps, nodes and directed edges. Ids are
// SQLite row ids (> 0); 0 means "none" or "not stored yet".

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace visnav::store {

/// What a node is in the thesis's topological map (sec. 3.1).
enum class NodeType { Room, Door, Corridor };
/// How the robot travels an edge: the edge type selects the behaviour set (sec. 3.1).
enum class EdgeType { Corridor, Door, OpenSpace };

/// "room", "door", "corridor": the spelling stored in nodes.type.
std::string_view nodeTypeName(NodeType type);
/// Inverse of nodeTypeName; StoreError on anything else.
NodeType nodeTypeFromName(std::string_view text);
/// "corridor", "door", "open_space": the spelling stored in edges.type.
std::string_view edgeTypeName(EdgeType type);
EdgeType edgeTypeFromName(std::string_view text);

/// The robot's odometry when the node was taught: thesis frame [x_R, z_R, theta_R], metres and
/// radians (docs/frames.md). For drawing the map only; never used to localize.
struct OdometryPose {
  double x = 0.0;
  double z = 0.0;
  double theta = 0.0;
  bool operator==(const OdometryPose&) const = default;
};

/// Where the map view draws a node the operator has moved: a point on the floor in the thesis
/// frame [x, z], metres, like OdometryPose. Display only; the odometry pose stays as taught.
struct DisplayPosition {
  double x = 0.0;
  double z = 0.0;
  bool operator==(const DisplayPosition&) const = default;
};

/// What Navigation does when traversing an edge fails. Stored as JSON in edges.failure_policy:
/// {"kind":"retry","n":3}, {"kind":"wait","s":2.5}, {"kind":"replan"}, {"kind":"abort"}.
struct FailurePolicy {
  enum class Kind { Retry, Wait, Replan, Abort };
  Kind kind = Kind::Replan;
  int retries = 0;           ///< Retry: attempts before giving up (then replan)
  double waitSeconds = 0.0;  ///< Wait: how long to wait for the way to clear
  bool operator==(const FailurePolicy&) const = default;

  std::string toJson() const;
  /// StoreError naming `where` (e.g. "edge 12") for malformed JSON or an unknown kind.
  static FailurePolicy fromJson(std::string_view json, std::string_view where);
};

struct MapRecord {
  std::int64_t id = 0;
  std::string name;
  std::string createdAt;  ///< UTC, "YYYY-MM-DDTHH:MM:SS.mmmZ"
  std::string notes;
};

struct NodeRecord {
  std::int64_t id = 0;
  std::int64_t mapId = 0;
  NodeType type = NodeType::Corridor;
  std::string name;
  OdometryPose pose;
  std::string createdAt;
  bool damaged = false;      ///< a stored blob of this node failed its check
  std::string damageReason;  ///< what failed, for the map view
  /// Set when the operator moved the node in the map view (schema 3); nullopt: drawn at pose.
  std::optional<DisplayPosition> display;
};

struct EdgeRecord {
  std::int64_t id = 0;
  std::int64_t mapId = 0;
  std::int64_t fromNode = 0;
  std::int64_t toNode = 0;
  EdgeType type = EdgeType::Corridor;
  std::vector<std::string> behaviours;  ///< behaviour names, stored as a JSON list
  FailurePolicy failurePolicy;
  double cost = 1.0;  ///< planner cost (>= 0)
  std::string createdAt;
};

/// A whole map without views: what the map view and the planner need.
struct MapGraph {
  MapRecord map;
  std::vector<NodeRecord> nodes;  ///< by id
  std::vector<EdgeRecord> edges;  ///< by id
};

}  // namespace visnav::store
