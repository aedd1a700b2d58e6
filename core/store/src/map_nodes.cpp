// MapRepository: nodes.

#include <cmath>

#include "map_rows.h"
#include "visnav/store/map_repository.h"
#include "write_scope.h"

namespace visnav::store {
namespace {

void checkPose(const Database& db, const OdometryPose& pose, std::string_view node) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.z) || !std::isfinite(pose.theta)) {
    throw StoreError("VisNav database " + db.path().string() + ": " + std::string(node) +
                     ": the odometry pose is not finite");
  }
}

}  // namespace

std::int64_t MapRepository::addNode(const NodeRecord& node) {
  checkPose(db_, node.pose, "new node \"" + node.name + "\"");
  detail::WriteScope scope(db_.handle());
  try {
    db_.prepare(
           "INSERT INTO nodes(map_id, type, name, odom_x, odom_z, odom_theta) "
           "VALUES (?1, ?2, ?3, ?4, ?5, ?6)")
        .bind(1, node.mapId)
        .bind(2, nodeTypeName(node.type))
        .bind(3, node.name)
        .bind(4, node.pose.x)
        .bind(5, node.pose.z)
        .bind(6, node.pose.theta)
        .run();
  } catch (const StoreError& e) {
    if (!detail::isConstraintError(e) || findMap(node.mapId)) throw;
    detail::throwMissing(db_, "map", node.mapId);
  }
  const auto id = sqlite3_last_insert_rowid(db_.handle());
  scope.commit();
  return id;
}

std::optional<NodeRecord> MapRepository::findNode(std::int64_t nodeId) const {
  auto st =
      db_.prepare("SELECT " + std::string(detail::kNodeColumns) + " FROM nodes WHERE id = ?1");
  st.bind(1, nodeId);
  if (!st.step()) return std::nullopt;
  return detail::readNode(st);
}

std::vector<NodeRecord> MapRepository::nodes(std::int64_t mapId) const {
  auto st = db_.prepare("SELECT " + std::string(detail::kNodeColumns) +
                        " FROM nodes WHERE map_id = ?1 ORDER BY id");
  st.bind(1, mapId);
  std::vector<NodeRecord> out;
  while (st.step()) out.push_back(detail::readNode(st));
  return out;
}

void MapRepository::setNodeType(std::int64_t nodeId, NodeType type) {
  changeOne("UPDATE nodes SET type = ?2 WHERE id = ?1", "node", nodeId,
            [&](Statement& st) { st.bind(2, nodeTypeName(type)); });
}

void MapRepository::renameNode(std::int64_t nodeId, std::string_view name) {
  changeOne("UPDATE nodes SET name = ?2 WHERE id = ?1", "node", nodeId,
            [&](Statement& st) { st.bind(2, name); });
}

void MapRepository::moveNode(std::int64_t nodeId, const OdometryPose& pose) {
  checkPose(db_, pose, "node " + std::to_string(nodeId));
  changeOne("UPDATE nodes SET odom_x = ?2, odom_z = ?3, odom_theta = ?4 WHERE id = ?1", "node",
            nodeId, [&](Statement& st) { st.bind(2, pose.x).bind(3, pose.z).bind(4, pose.theta); });
}

void MapRepository::deleteNode(std::int64_t nodeId) {
  // Edges, views and features go with it (ON DELETE CASCADE); missions lose their goal.
  changeOne("DELETE FROM nodes WHERE id = ?1", "node", nodeId, {});
}

void MapRepository::markDamaged(std::int64_t nodeId, std::string_view reason) {
  changeOne("UPDATE nodes SET damaged = 1, damage_reason = ?2 WHERE id = ?1", "node", nodeId,
            [&](Statement& st) { st.bind(2, reason); });
}

void MapRepository::clearDamaged(std::int64_t nodeId) {
  changeOne("UPDATE nodes SET damaged = 0, damage_reason = '' WHERE id = ?1", "node", nodeId, {});
}

}  // namespace visnav::store
