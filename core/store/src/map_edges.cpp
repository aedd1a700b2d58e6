// MapRepository: directed edges.

#include <cmath>

#include "map_rows.h"
#include "visnav/store/map_repository.h"
#include "write_scope.h"

namespace visnav::store {
namespace {

void checkCost(const Database& db, double cost, std::string_view edge) {
  if (!std::isfinite(cost) || cost < 0) {
    throw StoreError("VisNav database " + db.path().string() + ": " + std::string(edge) +
                     ": cost " + std::to_string(cost) + " must be finite and >= 0");
  }
}

}  // namespace

std::int64_t MapRepository::addEdge(const EdgeRecord& edge) {
  const std::string name =
      "edge " + std::to_string(edge.fromNode) + " -> " + std::to_string(edge.toNode);
  checkCost(db_, edge.cost, name);
  detail::WriteScope scope(db_.handle());
  try {
    db_.prepare(
           "INSERT INTO edges(map_id, from_node, to_node, type, behaviours, failure_policy, "
           "cost) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)")
        .bind(1, edge.mapId)
        .bind(2, edge.fromNode)
        .bind(3, edge.toNode)
        .bind(4, edgeTypeName(edge.type))
        .bind(5, detail::behavioursToJson(edge.behaviours))
        .bind(6, edge.failurePolicy.toJson())
        .bind(7, edge.cost)
        .run();
  } catch (const StoreError& e) {
    if (!detail::isConstraintError(e)) throw;
    const auto from = findNode(edge.fromNode);
    const auto to = findNode(edge.toNode);
    std::string why;
    if (!from || !to) {
      why = "node " + std::to_string(from ? edge.toNode : edge.fromNode) + " does not exist";
    } else if (edge.fromNode == edge.toNode) {
      why = "an edge must join two different nodes";
    } else if (from->mapId != edge.mapId || to->mapId != edge.mapId) {
      why = "both nodes must belong to map " + std::to_string(edge.mapId);
    } else {
      why = "this edge exists already (one per direction)";
    }
    throw StoreError("VisNav database " + db_.path().string() + ": cannot add " + name + ": " + why,
                     e.sqliteCode());
  }
  const auto id = sqlite3_last_insert_rowid(db_.handle());
  scope.commit();
  return id;
}

std::optional<EdgeRecord> MapRepository::findEdge(std::int64_t edgeId) const {
  auto st =
      db_.prepare("SELECT " + std::string(detail::kEdgeColumns) + " FROM edges WHERE id = ?1");
  st.bind(1, edgeId);
  if (!st.step()) return std::nullopt;
  return detail::readEdge(st, db_.path().string());
}

std::vector<EdgeRecord> MapRepository::edges(std::int64_t mapId) const {
  return graph(mapId).edges;
}

void MapRepository::removeEdge(std::int64_t edgeId) {
  changeOne("DELETE FROM edges WHERE id = ?1", "edge", edgeId, {});
}

void MapRepository::setEdgeType(std::int64_t edgeId, EdgeType type) {
  changeOne("UPDATE edges SET type = ?2 WHERE id = ?1", "edge", edgeId,
            [&](Statement& st) { st.bind(2, edgeTypeName(type)); });
}

void MapRepository::setEdgeCost(std::int64_t edgeId, double cost) {
  checkCost(db_, cost, "edge " + std::to_string(edgeId));
  changeOne("UPDATE edges SET cost = ?2 WHERE id = ?1", "edge", edgeId,
            [&](Statement& st) { st.bind(2, cost); });
}

void MapRepository::setEdgeBehaviours(std::int64_t edgeId,
                                      const std::vector<std::string>& behaviours) {
  changeOne("UPDATE edges SET behaviours = ?2 WHERE id = ?1", "edge", edgeId,
            [&](Statement& st) { st.bind(2, detail::behavioursToJson(behaviours)); });
}

void MapRepository::setFailurePolicy(std::int64_t edgeId, const FailurePolicy& policy) {
  changeOne("UPDATE edges SET failure_policy = ?2 WHERE id = ?1", "edge", edgeId,
            [&](Statement& st) { st.bind(2, policy.toJson()); });
}

}  // namespace visnav::store
