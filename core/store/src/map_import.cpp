// importMap: check a map file completely, then insert it with new ids in one transaction.

#include <random>

#include "attached_database.h"
#include "map_file_check.h"
#include "sqlite_util.h"
#include "visnav/store/map_exchange.h"
#include "visnav/store/map_repository.h"

namespace visnav::store {
namespace {

namespace fs = std::filesystem;

/// A private copy of the file to import: SQLite never opens (or leaves -wal/-shm next to) the
/// user's file, and an older schema can be migrated in the copy. Removed with its backups.
class ImportCopy {
 public:
  ImportCopy(const fs::path& source, const std::string& file) {
    std::random_device rd;
    path_ = fs::temp_directory_path() / ("visnav-import-" + std::to_string(rd()) + ".db");
    std::error_code ec;
    fs::copy_file(source, path_, ec);
    if (ec) {
      throw StoreError("VisNav map file " + file + ": cannot copy it for checking (" +
                       ec.message() + "); nothing was changed");
    }
  }
  ~ImportCopy() {
    std::error_code ec;
    const std::string prefix = path_.filename().string();
    for (const auto& entry : fs::directory_iterator(path_.parent_path(), ec)) {
      if (entry.path().filename().string().starts_with(prefix)) fs::remove(entry.path(), ec);
    }
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::int64_t maxId(Database& db, std::string_view table) {
  auto st = db.prepare("SELECT ifnull(max(id), 0) FROM main." + std::string(table));
  st.step();
  return st.columnInt64(0);
}

}  // namespace

ImportedMap importMap(Database& db, const fs::path& file, const std::optional<std::string>& name) {
  const std::string fileName = file.string();
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw StoreError("VisNav map file " + fileName + " does not exist or is not a file");
  // Identity first (SQLite header, application_id, not newer, quick_check), read-only.
  ImportCopy copy(file, fileName);
  detail::FileIdentity id;
  try {
    id = detail::probeExistingFile(copy.path(), currentSchemaVersion());
  } catch (const StoreError& e) {
    std::string why = e.what();
    if (const auto at = why.find(copy.path().string()); at != std::string::npos)
      why.replace(at, copy.path().string().size(), fileName);
    throw StoreError(why + " (map import; nothing was changed)", e.sqliteCode());
  }
  if (id.blank())
    throw StoreError("VisNav map file " + fileName + " is an empty database; nothing was changed");
  if (id.schemaVersion < currentSchemaVersion()) {
    Database::open(copy.path(), OpenMode::MustExist);  // migrates the private copy forward
  }

  detail::AttachedDatabase attached(db, copy.path(), "visnav_import");
  const auto checked = detail::checkMapFile(db, attached.alias(), fileName);

  MapRepository maps(db);
  ImportedMap out;
  out.counts = checked.counts;
  auto tx = db.beginTransaction();
  out.name = maps.freeMapName(name.value_or(checked.mapName));
  // New ids = old ids + the largest id in use: no collision, every reference keeps its target.
  const auto node = std::to_string(maxId(db, "nodes"));
  const auto view = std::to_string(maxId(db, "views"));
  const auto set = std::to_string(maxId(db, "object_sets"));
  const auto edge = std::to_string(maxId(db, "edges"));
  const auto mission = std::to_string(maxId(db, "missions"));
  const auto run = std::to_string(maxId(db, "mission_runs"));
  db.prepare(
        "INSERT INTO main.maps(name, created_at, notes) "
        "SELECT ?1, created_at, notes FROM visnav_import.maps")
      .bind(1, out.name)
      .run();
  out.mapId = sqlite3_last_insert_rowid(db.handle());
  const std::string m = std::to_string(out.mapId);
  // A run's measured numbers (schemas 4 and 6).
  const std::string runNumbers =
      "duration_s, distance_m, min_ttc_s, final_lateral_error_m, final_heading_error_deg, "
      "collisions, alignment_object, alignment_error_mm, alignment_error_deg";
  const std::string inserts[] = {
      "INSERT INTO main.nodes(id, map_id, type, name, odom_x, odom_z, odom_theta, created_at, "
      "damaged, damage_reason, display_x, display_z) SELECT id + " +
          node + ", " + m +
          ", type, name, odom_x, odom_z, "
          "odom_theta, created_at, damaged, damage_reason, display_x, display_z "
          "FROM visnav_import.nodes",
      "INSERT INTO main.object_sets(id, map_id, name, created_at) SELECT id + " + set +
          ", CASE WHEN map_id IS NULL THEN NULL ELSE " + m +
          " END, name, created_at FROM visnav_import.object_sets",
      "INSERT INTO main.views(id, node_id, object_set_id, camera, pan, tilt, fx, fy, cx, cy, "
      "width, height, distortion, created_at, image_format, image) SELECT id + " +
          view + ", node_id + " + node + ", object_set_id + " + set +
          ", camera, pan, tilt, fx, fy, cx, cy, width, height, distortion, created_at, "
          "image_format, image FROM visnav_import.views",
      "INSERT INTO main.features(view_id, count, extractor, descriptor_type, descriptor_cols, "
      "keypoints, descriptors, keypoints_crc32, descriptors_crc32) SELECT view_id + " +
          view +
          ", count, extractor, descriptor_type, descriptor_cols, keypoints, descriptors, "
          "keypoints_crc32, descriptors_crc32 FROM visnav_import.features",
      "INSERT INTO main.edges(id, map_id, from_node, to_node, type, behaviours, failure_policy, "
      "cost, created_at) SELECT id + " +
          edge + ", " + m + ", from_node + " + node + ", to_node + " + node +
          ", type, behaviours, failure_policy, cost, created_at FROM visnav_import.edges",
      "INSERT INTO main.missions(id, map_id, name, goal_node, created_at) SELECT id + " + mission +
          ", " + m + ", name, goal_node + " + node + ", created_at FROM visnav_import.missions",
      "INSERT INTO main.mission_runs(id, mission_id, started_at, ended_at, outcome, log, " +
          runNumbers + ") SELECT id + " + run + ", mission_id + " + mission +
          ", started_at, ended_at, outcome, log, " + runNumbers +
          " FROM visnav_import.mission_runs",
      "INSERT INTO main.object_views(view_id, name, pose, labels) SELECT view_id + " + view +
          ", name, pose, labels FROM visnav_import.object_views",
      "INSERT INTO main.view_graph_edges(from_view, to_view, shared, cost) SELECT from_view + " +
          view + ", to_view + " + view + ", shared, cost FROM visnav_import.view_graph_edges",
      "INSERT INTO main.cost_models(object_set_id, model, goal_view, created_at) SELECT "
      "object_set_id + " +
          set + ", model, goal_view + " + view + ", created_at FROM visnav_import.cost_models",
      "INSERT INTO main.workcell_placements(object_set_id, x, z, theta) SELECT object_set_id + " +
          set + ", x, z, theta FROM visnav_import.workcell_placements",
  };
  try {
    for (const auto& sql : inserts) db.prepare(sql).run();
    tx.commit();
  } catch (const StoreError& e) {
    throw StoreError("VisNav map file " + fileName + " cannot be imported into " +
                         db.path().string() + "; nothing was changed: " + e.what(),
                     e.sqliteCode());
  }
  return out;
}

}  // namespace visnav::store
