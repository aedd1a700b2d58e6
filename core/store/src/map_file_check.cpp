// The checks of a map file before import: structure, identity, consistency, every blob.

#include "map_file_check.h"

#include "image_codec.h"
#include "map_rows.h"
#include "view_rows.h"

namespace visnav::store::detail {
namespace {

std::int64_t count(Database& db, const std::string& sql) {
  auto st = db.prepare(sql);
  st.step();
  return st.columnInt64(0);
}

/// type/name/sql of every schema object, one line each, sorted.
std::string schemaOf(Database& db, std::string_view schema) {
  auto st = db.prepare("SELECT type || ' ' || name || ': ' || ifnull(sql, '') FROM " +
                       std::string(schema) +
                       ".sqlite_master WHERE name NOT LIKE 'sqlite_%' ORDER BY type, name");
  std::string out;
  while (st.step()) out += st.columnText(0) + "\n";
  return out;
}

}  // namespace

CheckedMapFile checkMapFile(Database& db, std::string_view alias, const std::string& file) {
  const std::string a(alias);
  const auto refuse = [&](const std::string& why) {
    return StoreError("VisNav map file " + file + " cannot be imported: " + why +
                      "; nothing was changed. Export the map again from its database");
  };

  auto integrity = db.prepare("PRAGMA " + a + ".integrity_check(3)");
  while (integrity.step()) {
    if (integrity.columnText(0) != "ok")
      throw refuse("it is damaged (" + integrity.columnText(0) + ")");
  }
  if (schemaOf(db, a) != schemaOf(db, "main"))
    throw refuse("its tables differ from this VisNav's schema " +
                 std::to_string(currentSchemaVersion()));
  if (db.prepare("PRAGMA " + a + ".foreign_key_check").step())
    throw refuse("rows refer to rows that are not in the file (foreign keys)");

  CheckedMapFile out;
  auto maps = db.prepare("SELECT id, name FROM " + a + ".maps");
  std::int64_t mapId = 0;
  int mapCount = 0;
  while (maps.step()) {
    ++mapCount;
    mapId = maps.columnInt64(0);
    out.mapName = maps.columnText(1);
  }
  if (mapCount != 1) throw refuse("it holds " + std::to_string(mapCount) + " maps, not one");
  const std::string m = std::to_string(mapId);
  const std::int64_t strays =
      count(db, "SELECT count(*) FROM " + a + ".nodes WHERE map_id <> " + m) +
      count(db, "SELECT count(*) FROM " + a +
                    ".object_sets WHERE map_id IS NOT NULL AND map_id <> " + m) +
      count(db, "SELECT count(*) FROM " + a + ".missions WHERE map_id <> " + m) +
      count(db, "SELECT count(*) FROM " + a + ".edges e JOIN " + a +
                    ".nodes f ON f.id = e.from_node JOIN " + a +
                    ".nodes t ON t.id = e.to_node WHERE e.map_id <> " + m + " OR f.map_id <> " + m +
                    " OR t.map_id <> " + m);
  if (strays != 0) throw refuse(std::to_string(strays) + " rows belong to another map");

  // Every edge's JSON, every view's fields and image signature, every feature blob.
  auto edges = db.prepare("SELECT " + std::string(kEdgeColumns) + " FROM " + a + ".edges");
  try {
    while (edges.step()) readEdge(edges, file);
    auto views = db.prepare("SELECT " + std::string(kViewColumns) + ", v.image, " +
                            std::string(kFeatureColumns) + " FROM " + a + ".views v LEFT JOIN " +
                            a + ".features f ON f.view_id = v.id");
    while (views.step()) {
      const ViewRecord v = readView(views, file);
      const auto image = views.columnBlob(kViewColumnCount);
      if (auto problem = imageProblem(v.imageFormat, image))
        throw refuse("view " + std::to_string(v.id) + ": " + *problem);
      readCheckedFeatures(views, kViewColumnCount + 1, v.id, v.nodeId, file);
    }
  } catch (const FeatureBlobError& e) {
    throw refuse(e.what());
  } catch (const StoreError& e) {
    const std::string what = e.what();
    if (what.starts_with("VisNav map file")) throw;
    throw refuse(what);
  }
  out.counts = {count(db, "SELECT count(*) FROM " + a + ".nodes"),
                count(db, "SELECT count(*) FROM " + a + ".views"),
                count(db, "SELECT count(*) FROM " + a + ".features"),
                count(db, "SELECT count(*) FROM " + a + ".edges"),
                count(db, "SELECT count(*) FROM " + a + ".object_sets"),
                count(db, "SELECT count(*) FROM " + a + ".missions")};
  return out;
}

}  // namespace visnav::store::detail
