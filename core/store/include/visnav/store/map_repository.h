#pragma once
// Maps, their nodes and directed edges. Every write commits at once, or joins the caller's open
// transaction (Database::beginTransaction) as a savepoint, so several edits can be one undo step.
// An unknown id, a duplicate name or an edge that breaks a constraint is a StoreError naming the
// row; nothing is changed then.
//
//   MapRepository maps(db);
//   const auto map = maps.createMap("ground floor");
//   const auto a = maps.addNode({.mapId = map, .type = NodeType::Door, .name = "lab"});

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "visnav/store/map_records.h"

namespace visnav::store {

class Database;
class Statement;

class MapRepository {
 public:
  explicit MapRepository(Database& db) : db_(db) {}

  // Maps.
  std::int64_t createMap(std::string_view name, std::string_view notes = {});
  std::vector<MapRecord> listMaps() const;  ///< by name
  std::optional<MapRecord> findMap(std::int64_t mapId) const;
  std::optional<MapRecord> findMapByName(std::string_view name) const;
  void renameMap(std::int64_t mapId, std::string_view name);
  void setMapNotes(std::int64_t mapId, std::string_view notes);
  /// Deletes the map with its nodes, views, features, edges, object sets and missions.
  void deleteMap(std::int64_t mapId);
  /// "name" if free, else "name (2)", "name (3)", ...
  std::string freeMapName(std::string_view name) const;

  // Nodes. addNode uses mapId, type, name and pose of `node`.
  std::int64_t addNode(const NodeRecord& node);
  std::optional<NodeRecord> findNode(std::int64_t nodeId) const;
  std::vector<NodeRecord> nodes(std::int64_t mapId) const;
  void setNodeType(std::int64_t nodeId, NodeType type);
  void renameNode(std::int64_t nodeId, std::string_view name);
  void moveNode(std::int64_t nodeId, const OdometryPose& pose);
  /// Where the map view draws the node (an operator's drag); nullopt: back to its odometry pose.
  /// The odometry pose is not changed.
  void setDisplayPosition(std::int64_t nodeId, const std::optional<DisplayPosition>& position);
  /// Deletes the node with its edges (both directions) and its views and features.
  void deleteNode(std::int64_t nodeId);
  /// Flag a node whose stored data failed a check; the map view shows `reason`.
  void markDamaged(std::int64_t nodeId, std::string_view reason);
  void clearDamaged(std::int64_t nodeId);

  // Edges. addEdge uses every field of `edge` but id and createdAt; both nodes must be of
  // edge.mapId; one edge per ordered pair (from, to).
  std::int64_t addEdge(const EdgeRecord& edge);
  std::optional<EdgeRecord> findEdge(std::int64_t edgeId) const;
  std::vector<EdgeRecord> edges(std::int64_t mapId) const;
  void removeEdge(std::int64_t edgeId);
  void setEdgeType(std::int64_t edgeId, EdgeType type);
  void setEdgeCost(std::int64_t edgeId, double cost);
  void setEdgeBehaviours(std::int64_t edgeId, const std::vector<std::string>& behaviours);
  void setFailurePolicy(std::int64_t edgeId, const FailurePolicy& policy);

  /// The map with all its nodes and edges: two indexed queries.
  MapGraph graph(std::int64_t mapId) const;

 private:
  /// Run an UPDATE/DELETE on one row; StoreError "no <what> <id>" if it matched none.
  void changeOne(std::string_view sql, std::string_view what, std::int64_t id,
                 const std::function<void(Statement&)>& bindRest);

  Database& db_;
};

}  // namespace visnav::store
