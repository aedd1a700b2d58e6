#pragma once
// Rows exactly as stored, to put back after a delete: what undo of "delete node" and "remove
// edge" in the map editor needs. A node's snapshot holds the node row, its views (images
// included), their features rows (blobs and CRC-32s byte for byte, also when damaged), every
// edge from or to it, and the missions whose goal it is (their goal_node becomes NULL on
// delete). Restoring inserts the same rows with the same ids in one transaction (or a savepoint
// of the caller's), so every id other code holds stays valid.
//
//   const auto snap = snapshotNode(db, nodeId);   // before the delete
//   MapRepository(db).deleteNode(nodeId);
//   restoreRows(db, snap);                        // undo: node, views, features, edges, goals
//
// Restoring fails with a StoreError, changing nothing, when an id has been taken meanwhile
// (SQLite reuses the largest row id after it is deleted) or an edge's other node is gone.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace visnav::store {

class Database;

/// One stored value: NULL, INTEGER, REAL, TEXT or BLOB.
using StoredValue =
    std::variant<std::monostate, std::int64_t, double, std::string, std::vector<std::byte>>;

/// Rows of one table with the table's columns at the time of the snapshot.
struct StoredRows {
  std::string table;
  std::vector<std::string> columns;
  std::vector<std::vector<StoredValue>> rows;
  bool operator==(const StoredRows&) const = default;
};

struct RowSnapshot {
  std::string what;                ///< "node 12", "edge 7": for messages
  std::vector<StoredRows> tables;  ///< in insertion order (parents first)
  /// Missions whose goal_node pointed at the node; restored when still NULL.
  std::vector<std::int64_t> missionsWithGoal;
  std::int64_t goalNode = 0;

  /// Number of rows of `table` in the snapshot.
  std::size_t rowCount(std::string_view table) const;
  bool operator==(const RowSnapshot&) const = default;
};

/// The node with its views, features, edges (both directions) and mission goals.
/// StoreError if there is no such node.
RowSnapshot snapshotNode(const Database& db, std::int64_t nodeId);
/// One edge row. StoreError if there is no such edge.
RowSnapshot snapshotEdge(const Database& db, std::int64_t edgeId);
/// Insert the rows back with their ids (one transaction, or a savepoint of the caller's).
void restoreRows(Database& db, const RowSnapshot& snapshot);

}  // namespace visnav::store
