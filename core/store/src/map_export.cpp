// exportMap: one map into a fresh VisNav database file (format: map_exchange.h).

#include <sqlite3.h>

#include "attached_database.h"
#include "map_rows.h"
#include "sqlite_util.h"
#include "visnav/store/map_exchange.h"
#include "visnav/store/map_repository.h"

namespace visnav::store {
namespace {

namespace fs = std::filesystem;

void removeDatabaseFiles(const fs::path& file) {
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm", "-journal"})
    fs::remove(file.string() + suffix, ec);
}

/// INSERT INTO x.<table> SELECT * FROM main.<table> WHERE <where> (?1 = the map id).
void copyRows(Database& db, std::string_view table, std::string_view where, std::int64_t mapId) {
  auto st = db.prepare("INSERT INTO visnav_export." + std::string(table) + " SELECT * FROM main." +
                       std::string(table) + " WHERE " + std::string(where));
  if (where.find("?1") != std::string_view::npos) st.bind(1, mapId);
  st.run();
}

std::int64_t countOf(Database& db, std::string_view table) {
  auto st = db.prepare("SELECT count(*) FROM visnav_export." + std::string(table));
  st.step();
  return st.columnInt64(0);
}

}  // namespace

MapFileCounts exportMap(Database& db, std::int64_t mapId, const fs::path& file) {
  const auto map = MapRepository(db).findMap(mapId);
  if (!map) detail::throwMissing(db, "map", mapId);
  std::error_code ec;
  if (fs::exists(file, ec)) {
    throw StoreError("VisNav map export " + file.string() +
                     ": the file exists already; choose a new file name");
  }
  fs::path tmp = file;
  tmp += ".tmp";
  removeDatabaseFiles(tmp);
  MapFileCounts counts;
  try {
    {
      // A complete empty VisNav database (schema, ids), then a plain rollback journal so the
      // export is one self-contained file.
      auto out = Database::open(tmp, OpenMode::CreateIfMissing);
      out.exec("PRAGMA journal_mode = DELETE");
      out.setMeta("exported_map", map->name);
      out.exec(
          "INSERT INTO meta(key, value) VALUES "
          "('exported_at', strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))");
    }
    {
      detail::AttachedDatabase target(db, tmp, "visnav_export");
      // A read transaction on the source (BEGIN, not IMMEDIATE): the writer thread goes on.
      detail::exec(db.handle(), "BEGIN", "cannot start the export");
      try {
        const std::string nodesOfMap = "(SELECT id FROM main.nodes WHERE map_id = ?1)";
        const std::string setsOfMap = "(SELECT id FROM main.object_sets WHERE map_id = ?1)";
        copyRows(db, "maps", "id = ?1", mapId);
        copyRows(db, "nodes", "map_id = ?1", mapId);
        copyRows(db, "object_sets", "map_id = ?1", mapId);
        copyRows(db, "views", "node_id IN " + nodesOfMap + " OR object_set_id IN " + setsOfMap,
                 mapId);
        const std::string exportedViews = "(SELECT id FROM visnav_export.views)";
        const std::string exportedSets = "(SELECT id FROM visnav_export.object_sets)";
        copyRows(db, "features", "view_id IN " + exportedViews, mapId);
        // The object sets' view graphs, cost models and workcell placements (schemas 5, 7).
        copyRows(db, "object_views", "view_id IN " + exportedViews, mapId);
        copyRows(db, "view_graph_edges", "from_view IN " + exportedViews, mapId);
        copyRows(db, "cost_models", "object_set_id IN " + exportedSets, mapId);
        copyRows(db, "workcell_placements", "object_set_id IN " + exportedSets, mapId);
        copyRows(db, "edges", "map_id = ?1", mapId);
        copyRows(db, "missions", "map_id = ?1", mapId);
        copyRows(db, "mission_runs", "mission_id IN (SELECT id FROM visnav_export.missions)",
                 mapId);
        counts = {countOf(db, "nodes"), countOf(db, "views"),       countOf(db, "features"),
                  countOf(db, "edges"), countOf(db, "object_sets"), countOf(db, "missions")};
        detail::exec(db.handle(), "COMMIT", "cannot finish the export");
      } catch (...) {
        sqlite3_exec(db.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
        throw;
      }
    }
    fs::rename(tmp, file, ec);
    if (ec) {
      throw StoreError("VisNav map export " + file.string() + ": cannot move the finished file " +
                       "into place (" + ec.message() + ")");
    }
  } catch (const StoreError& e) {
    removeDatabaseFiles(tmp);
    throw StoreError("VisNav map export " + file.string() + " of map \"" + map->name +
                         "\" failed; nothing was written: " + e.what(),
                     e.sqliteCode());
  }
  return counts;
}

}  // namespace visnav::store
