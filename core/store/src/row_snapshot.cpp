// Snapshots of stored rows and their restoration with the same ids (row_snapshot.h).

#include "visnav/store/row_snapshot.h"

#include <sqlite3.h>

#include <algorithm>

#include "map_rows.h"
#include "sqlite_util.h"
#include "write_scope.h"

namespace visnav::store {
namespace {

/// sqlite3_stmt owned for one query; Statement has no typed column access.
struct RawQuery {
  RawQuery(sqlite3* db, const std::string& sql) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr) != SQLITE_OK)
      detail::throwSqlite(db, "cannot read rows for a snapshot");
  }
  ~RawQuery() { sqlite3_finalize(st); }
  RawQuery(const RawQuery&) = delete;
  RawQuery& operator=(const RawQuery&) = delete;
  sqlite3_stmt* st = nullptr;
};

StoredValue valueAt(sqlite3_stmt* st, int c) {
  switch (sqlite3_column_type(st, c)) {
    case SQLITE_INTEGER:
      return std::int64_t{sqlite3_column_int64(st, c)};
    case SQLITE_FLOAT:
      return sqlite3_column_double(st, c);
    case SQLITE_TEXT:
      return std::string(reinterpret_cast<const char*>(sqlite3_column_text(st, c)),
                         static_cast<std::size_t>(sqlite3_column_bytes(st, c)));
    case SQLITE_BLOB: {
      const auto* p = static_cast<const std::byte*>(sqlite3_column_blob(st, c));
      return std::vector<std::byte>(p, p + sqlite3_column_bytes(st, c));
    }
    default:
      return std::monostate{};
  }
}

/// SELECT * FROM <table> WHERE <where> ORDER BY rowid, ?1 = id.
StoredRows readRows(const Database& db, const std::string& table, const std::string& where,
                    std::int64_t id) {
  RawQuery q(db.handle(), "SELECT * FROM " + table + " WHERE " + where + " ORDER BY rowid");
  sqlite3_bind_int64(q.st, 1, id);
  StoredRows out;
  out.table = table;
  const int n = sqlite3_column_count(q.st);
  for (int c = 0; c < n; ++c) out.columns.emplace_back(sqlite3_column_name(q.st, c));
  int rc;
  while ((rc = sqlite3_step(q.st)) == SQLITE_ROW) {
    std::vector<StoredValue> row;
    for (int c = 0; c < n; ++c) row.push_back(valueAt(q.st, c));
    out.rows.push_back(std::move(row));
  }
  if (rc != SQLITE_DONE) detail::throwSqlite(db.handle(), "cannot read " + table + " rows");
  return out;
}

void bindValue(Statement& st, int index, const StoredValue& v) {
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::monostate>) {
          st.bindNull(index);
        } else if constexpr (std::is_same_v<T, std::vector<std::byte>>) {
          st.bindBlob(index, x);
        } else if constexpr (std::is_same_v<T, std::string>) {
          st.bind(index, std::string_view(x));
        } else {
          st.bind(index, x);
        }
      },
      v);
}

}  // namespace

std::size_t RowSnapshot::rowCount(std::string_view table) const {
  const auto it =
      std::find_if(tables.begin(), tables.end(), [&](const auto& t) { return t.table == table; });
  return it == tables.end() ? 0 : it->rows.size();
}

RowSnapshot snapshotNode(const Database& db, std::int64_t nodeId) {
  RowSnapshot s;
  s.what = "node " + std::to_string(nodeId);
  s.tables.push_back(readRows(db, "nodes", "id = ?1", nodeId));
  if (s.tables.front().rows.empty()) detail::throwMissing(db, "node", nodeId);
  s.tables.push_back(readRows(db, "views", "node_id = ?1", nodeId));
  s.tables.push_back(
      readRows(db, "features", "view_id IN (SELECT id FROM views WHERE node_id = ?1)", nodeId));
  s.tables.push_back(readRows(db, "edges", "from_node = ?1 OR to_node = ?1", nodeId));
  auto goals = db.prepare("SELECT id FROM missions WHERE goal_node = ?1 ORDER BY id");
  goals.bind(1, nodeId);
  while (goals.step()) s.missionsWithGoal.push_back(goals.columnInt64(0));
  s.goalNode = nodeId;
  return s;
}

RowSnapshot snapshotEdge(const Database& db, std::int64_t edgeId) {
  RowSnapshot s;
  s.what = "edge " + std::to_string(edgeId);
  s.tables.push_back(readRows(db, "edges", "id = ?1", edgeId));
  if (s.tables.front().rows.empty()) detail::throwMissing(db, "edge", edgeId);
  return s;
}

void restoreRows(Database& db, const RowSnapshot& snapshot) {
  detail::WriteScope scope(db.handle());
  for (const auto& t : snapshot.tables) {
    if (t.rows.empty()) continue;
    std::string cols, params;
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      cols += (c ? ", " : "") + t.columns[c];
      params += (c ? ", ?" : "?") + std::to_string(c + 1);
    }
    auto st = db.prepare("INSERT INTO " + t.table + "(" + cols + ") VALUES (" + params + ")");
    for (const auto& row : t.rows) {
      st.reset();
      for (std::size_t c = 0; c < row.size(); ++c) bindValue(st, static_cast<int>(c + 1), row[c]);
      try {
        st.run();
      } catch (const StoreError& e) {
        if (!detail::isConstraintError(e)) throw;
        throw StoreError("VisNav database " + db.path().string() + ": cannot restore " +
                             snapshot.what + ": a row of " + t.table +
                             " conflicts with the database as it is now (its id was taken "
                             "meanwhile, or a node it refers to is gone): " +
                             e.what(),
                         e.sqliteCode());
      }
    }
  }
  if (!snapshot.missionsWithGoal.empty()) {
    auto st = db.prepare("UPDATE missions SET goal_node = ?2 WHERE id = ?1 AND goal_node IS NULL");
    for (const auto mission : snapshot.missionsWithGoal) {
      st.reset();
      st.bind(1, mission).bind(2, snapshot.goalNode).run();
    }
  }
  scope.commit();
}

}  // namespace visnav::store
