// MapRepository: the maps themselves and the whole-graph query (nodes: map_nodes.cpp, edges:
// map_edges.cpp).

#include "visnav/store/map_repository.h"

#include "map_rows.h"
#include "write_scope.h"

namespace visnav::store {
namespace {

constexpr std::string_view kMapColumns = "id, name, created_at, notes";

MapRecord readMap(const Statement& st) {
  return {st.columnInt64(0), st.columnText(1), st.columnText(2), st.columnText(3)};
}

void checkName(const Database& db, std::string_view name) {
  if (name.empty())
    throw StoreError("VisNav database " + db.path().string() + ": a map needs a name");
}

}  // namespace

void MapRepository::changeOne(std::string_view sql, std::string_view what, std::int64_t id,
                              const std::function<void(Statement&)>& bindRest) {
  detail::WriteScope scope(db_.handle());
  auto st = db_.prepare(sql);
  st.bind(1, id);
  if (bindRest) bindRest(st);
  st.run();
  if (sqlite3_changes(db_.handle()) == 0) detail::throwMissing(db_, what, id);
  scope.commit();
}

std::int64_t MapRepository::createMap(std::string_view name, std::string_view notes) {
  checkName(db_, name);
  detail::WriteScope scope(db_.handle());
  try {
    db_.prepare("INSERT INTO maps(name, notes) VALUES (?1, ?2)").bind(1, name).bind(2, notes).run();
  } catch (const StoreError& e) {
    if (!detail::isUniqueError(e)) throw;
    throw StoreError("VisNav database " + db_.path().string() + ": a map named \"" +
                         std::string(name) + "\" already exists; choose another name",
                     e.sqliteCode());
  }
  const auto id = sqlite3_last_insert_rowid(db_.handle());
  scope.commit();
  return id;
}

std::vector<MapRecord> MapRepository::listMaps() const {
  auto st = db_.prepare("SELECT " + std::string(kMapColumns) + " FROM maps ORDER BY name");
  std::vector<MapRecord> out;
  while (st.step()) out.push_back(readMap(st));
  return out;
}

std::optional<MapRecord> MapRepository::findMap(std::int64_t mapId) const {
  auto st = db_.prepare("SELECT " + std::string(kMapColumns) + " FROM maps WHERE id = ?1");
  st.bind(1, mapId);
  if (!st.step()) return std::nullopt;
  return readMap(st);
}

std::optional<MapRecord> MapRepository::findMapByName(std::string_view name) const {
  auto st = db_.prepare("SELECT " + std::string(kMapColumns) + " FROM maps WHERE name = ?1");
  st.bind(1, name);
  if (!st.step()) return std::nullopt;
  return readMap(st);
}

void MapRepository::renameMap(std::int64_t mapId, std::string_view name) {
  checkName(db_, name);
  try {
    changeOne("UPDATE maps SET name = ?2 WHERE id = ?1", "map", mapId,
              [&](Statement& st) { st.bind(2, name); });
  } catch (const StoreError& e) {
    if (!detail::isUniqueError(e)) throw;
    throw StoreError("VisNav database " + db_.path().string() + ": cannot rename map " +
                         std::to_string(mapId) + ": a map named \"" + std::string(name) +
                         "\" already exists",
                     e.sqliteCode());
  }
}

void MapRepository::setMapNotes(std::int64_t mapId, std::string_view notes) {
  changeOne("UPDATE maps SET notes = ?2 WHERE id = ?1", "map", mapId,
            [&](Statement& st) { st.bind(2, notes); });
}

void MapRepository::deleteMap(std::int64_t mapId) {
  changeOne("DELETE FROM maps WHERE id = ?1", "map", mapId, {});
}

std::string MapRepository::freeMapName(std::string_view name) const {
  std::string candidate(name);
  for (int n = 2; findMapByName(candidate); ++n)
    candidate = std::string(name) + " (" + std::to_string(n) + ")";
  return candidate;
}

MapGraph MapRepository::graph(std::int64_t mapId) const {
  MapGraph g;
  auto map = findMap(mapId);
  if (!map) detail::throwMissing(db_, "map", mapId);
  g.map = std::move(*map);
  auto nodes = db_.prepare("SELECT " + std::string(detail::kNodeColumns) +
                           " FROM nodes WHERE map_id = ?1 ORDER BY id");
  nodes.bind(1, mapId);
  while (nodes.step()) g.nodes.push_back(detail::readNode(nodes));
  auto edges = db_.prepare("SELECT " + std::string(detail::kEdgeColumns) +
                           " FROM edges WHERE map_id = ?1 ORDER BY id");
  edges.bind(1, mapId);
  const std::string file = db_.path().string();
  while (edges.step()) g.edges.push_back(detail::readEdge(edges, file));
  return g;
}

}  // namespace visnav::store
