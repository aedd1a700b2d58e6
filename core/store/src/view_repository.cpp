// ViewRepository: views with their features, and object reference-view sets.

#include "visnav/store/view_repository.h"

#include <nlohmann/json.hpp>

#include "image_codec.h"
#include "map_rows.h"
#include "view_rows.h"
#include "write_scope.h"

namespace visnav::store {

void checkStoredFeatures(const FeatureBlob& blob, std::uint32_t keypointsCrc,
                         std::uint32_t descriptorsCrc, std::int64_t viewId, std::int64_t nodeId,
                         std::string_view file) {
  const std::string where = "VisNav database " + std::string(file) + ": view " +
                            std::to_string(viewId) +
                            (nodeId ? " of node " + std::to_string(nodeId) : std::string()) +
                            ": stored features are damaged (";
  const std::string advice = "); mark the node damaged and teach it again";
  if (auto problem = blob.lengthProblem()) {
    const std::string field = problem->starts_with("descriptors") ? "descriptors" : "keypoints";
    throw FeatureBlobError(where + *problem + advice, viewId, nodeId, field);
  }
  if (crc32Of(blob.keypoints) != keypointsCrc)
    throw FeatureBlobError(where + "keypoints: CRC-32 mismatch" + advice, viewId, nodeId,
                           "keypoints");
  if (crc32Of(blob.descriptors) != descriptorsCrc)
    throw FeatureBlobError(where + "descriptors: CRC-32 mismatch" + advice, viewId, nodeId,
                           "descriptors");
}

std::int64_t ViewRepository::addView(const ViewRecord& view) {
  const std::string file = db_.path().string();
  const auto refuse = [&](const std::string& why) {
    return StoreError("VisNav database " + file + ": cannot add a view" +
                      (view.nodeId ? " to node " + std::to_string(view.nodeId) : std::string()) +
                      ": " + why);
  };
  if ((view.nodeId != 0) == (view.objectSetId != 0))
    throw refuse("a view belongs to exactly one node or one object set");
  if (auto problem = detail::imageProblem(view.imageFormat, view.image)) throw refuse(*problem);
  if (view.features) {
    if (auto problem = view.features->lengthProblem()) throw refuse("features: " + *problem);
  }
  detail::WriteScope scope(db_.handle());
  auto st = db_.prepare(
      "INSERT INTO views(node_id, object_set_id, camera, pan, tilt, fx, fy, cx, cy, width, "
      "height, distortion, image_format, image) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14)");
  view.nodeId ? st.bind(1, view.nodeId) : st.bindNull(1);
  view.objectSetId ? st.bind(2, view.objectSetId) : st.bindNull(2);
  const auto& k = view.intrinsics;
  st.bind(3, cameraKindName(view.camera)).bind(4, view.pan).bind(5, view.tilt);
  st.bind(6, k.fx).bind(7, k.fy).bind(8, k.cx).bind(9, k.cy).bind(10, k.width).bind(11, k.height);
  st.bind(12, nlohmann::json(k.distortion).dump()).bind(13, imageFormatName(view.imageFormat));
  view.imageFormat == ImageFormat::None ? st.bindNull(14) : st.bindBlob(14, view.image);
  try {
    st.run();
  } catch (const StoreError& e) {
    if (!detail::isConstraintError(e)) throw;
    throw StoreError(refuse(view.nodeId ? "the node does not exist or a field is out of range"
                                        : "the object set does not exist or a field is out of "
                                          "range")
                             .what() +
                         std::string(" (") + e.what() + ")",
                     e.sqliteCode());
  }
  const auto id = sqlite3_last_insert_rowid(db_.handle());
  if (view.features) detail::insertFeatures(db_, id, *view.features);
  scope.commit();
  return id;
}

void ViewRepository::deleteView(std::int64_t viewId) {
  detail::WriteScope scope(db_.handle());
  db_.prepare("DELETE FROM views WHERE id = ?1").bind(1, viewId).run();
  if (sqlite3_changes(db_.handle()) == 0) detail::throwMissing(db_, "view", viewId);
  scope.commit();
}

std::vector<ViewRecord> ViewRepository::viewsWhere(std::string_view column, std::int64_t id,
                                                   WithImages images) const {
  auto st = db_.prepare(std::string("SELECT ") + std::string(detail::kViewColumns) + ", " +
                        (images == WithImages::Yes ? "v.image" : "NULL") + ", " +
                        std::string(detail::kFeatureColumns) +
                        " FROM views v LEFT JOIN features f ON f.view_id = v.id WHERE v." +
                        std::string(column) + " = ?1 ORDER BY v.id");
  st.bind(1, id);
  std::vector<ViewRecord> out;
  const std::string file = db_.path().string();
  while (st.step()) {
    ViewRecord v = detail::readView(st, file);
    if (images == WithImages::Yes && !st.columnIsNull(detail::kViewColumnCount))
      v.image = st.columnBlob(detail::kViewColumnCount);
    v.features =
        detail::readCheckedFeatures(st, detail::kViewColumnCount + 1, v.id, v.nodeId, file);
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<ViewRecord> ViewRepository::viewsOfNode(std::int64_t nodeId, WithImages images) const {
  return viewsWhere("node_id", nodeId, images);
}

std::vector<ViewRecord> ViewRepository::viewsOfObjectSet(std::int64_t objectSetId,
                                                         WithImages images) const {
  return viewsWhere("object_set_id", objectSetId, images);
}

std::optional<FeatureBlob> ViewRepository::features(std::int64_t viewId) const {
  auto st = db_.prepare("SELECT v.node_id, " + std::string(detail::kFeatureColumns) +
                        " FROM views v LEFT JOIN features f ON f.view_id = v.id WHERE v.id = ?1");
  st.bind(1, viewId);
  if (!st.step()) detail::throwMissing(db_, "view", viewId);
  return detail::readCheckedFeatures(st, 1, viewId, st.columnInt64(0), db_.path().string());
}

std::vector<std::byte> ViewRepository::image(std::int64_t viewId) const {
  auto st = db_.prepare("SELECT image FROM views WHERE id = ?1");
  st.bind(1, viewId);
  if (!st.step()) detail::throwMissing(db_, "view", viewId);
  return st.columnBlob(0);
}

namespace {

/// Memory-mapped reads for one bulk query: SQLite then reads pages without a pread and a copy
/// each (a 1 000-node map is ~45 MB of blobs). Restored afterwards, so an I/O error on this
/// connection surfaces as a mapped-memory fault only during the load itself.
class MappedReads {
 public:
  explicit MappedReads(const Database& db) : db_(db) {
    auto st = db_.prepare("PRAGMA mmap_size");
    previous_ = st.step() ? st.columnInt64(0) : 0;
    set(kBulkMmapBytes);
  }
  ~MappedReads() {
    try {
      set(previous_);
    } catch (const StoreError&) {  // leave it mapped; the connection still works
    }
  }
  MappedReads(const MappedReads&) = delete;
  MappedReads& operator=(const MappedReads&) = delete;

 private:
  static constexpr std::int64_t kBulkMmapBytes = std::int64_t{1} << 30;
  void set(std::int64_t bytes) {
    auto st = db_.prepare("PRAGMA mmap_size = " + std::to_string(bytes));
    while (st.step()) {
    }
  }
  const Database& db_;
  std::int64_t previous_ = 0;
};

}  // namespace

MapFeatures ViewRepository::loadMapFeatures(std::int64_t mapId) const {
  const MappedReads mapped(db_);
  auto st = db_.prepare("SELECT v.id, v.node_id, v.camera, v.pan, v.tilt, " +
                        std::string(detail::kFeatureColumns) +
                        " FROM nodes n JOIN views v ON v.node_id = n.id "
                        "JOIN features f ON f.view_id = v.id WHERE n.map_id = ?1 "
                        "ORDER BY n.id, v.id");
  st.bind(1, mapId);
  MapFeatures out;
  const std::string file = db_.path().string();
  while (st.step()) {
    ViewFeatures vf;
    vf.viewId = st.columnInt64(0);
    vf.nodeId = st.columnInt64(1);
    vf.camera = cameraKindFromName(st.columnText(2));
    vf.pan = st.columnDouble(3);
    vf.tilt = st.columnDouble(4);
    try {
      vf.features = *detail::readCheckedFeatures(st, 5, vf.viewId, vf.nodeId, file);
    } catch (const FeatureBlobError& e) {
      out.damaged.push_back(e);
      continue;
    }
    out.views.push_back(std::move(vf));
  }
  return out;
}

std::int64_t ViewRepository::createObjectSet(std::int64_t mapId, std::string_view name) {
  detail::WriteScope scope(db_.handle());
  auto st = db_.prepare("INSERT INTO object_sets(map_id, name) VALUES (?1, ?2)");
  mapId ? st.bind(1, mapId) : st.bindNull(1);
  st.bind(2, name).run();
  const auto id = sqlite3_last_insert_rowid(db_.handle());
  scope.commit();
  return id;
}

std::vector<ObjectSetRecord> ViewRepository::objectSets(std::int64_t mapId) const {
  auto st = db_.prepare(
      "SELECT id, ifnull(map_id, 0), name, created_at FROM object_sets "
      "WHERE map_id IS ?1 ORDER BY id");
  mapId ? st.bind(1, mapId) : st.bindNull(1);
  std::vector<ObjectSetRecord> out;
  while (st.step())
    out.push_back({st.columnInt64(0), st.columnInt64(1), st.columnText(2), st.columnText(3)});
  return out;
}

void ViewRepository::deleteObjectSet(std::int64_t objectSetId) {
  detail::WriteScope scope(db_.handle());
  db_.prepare("DELETE FROM object_sets WHERE id = ?1").bind(1, objectSetId).run();
  if (sqlite3_changes(db_.handle()) == 0) detail::throwMissing(db_, "object set", objectSetId);
  scope.commit();
}

}  // namespace visnav::store
