#include "view_rows.h"

#include <nlohmann/json.hpp>

#include "visnav/store/view_repository.h"

namespace visnav::store::detail {

ViewRecord readView(const Statement& st, std::string_view file) {
  ViewRecord v;
  v.id = st.columnInt64(0);
  v.nodeId = st.columnInt64(1);
  v.objectSetId = st.columnInt64(2);
  v.camera = cameraKindFromName(st.columnText(3));
  v.pan = st.columnDouble(4);
  v.tilt = st.columnDouble(5);
  auto& k = v.intrinsics;
  k.fx = st.columnDouble(6);
  k.fy = st.columnDouble(7);
  k.cx = st.columnDouble(8);
  k.cy = st.columnDouble(9);
  k.width = static_cast<int>(st.columnInt64(10));
  k.height = static_cast<int>(st.columnInt64(11));
  const auto distortion = nlohmann::json::parse(st.columnText(12), nullptr, false);
  for (const auto& c : distortion.is_array() ? distortion : nlohmann::json::array()) {
    if (!c.is_number()) {
      throw StoreError("VisNav database " + std::string(file) + ": view " + std::to_string(v.id) +
                       ": distortion is not a list of numbers");
    }
    k.distortion.push_back(c.get<double>());
  }
  v.createdAt = st.columnText(13);
  v.imageFormat = imageFormatFromName(st.columnText(14));
  return v;
}

std::optional<FeatureBlob> readCheckedFeatures(const Statement& st, int first, std::int64_t viewId,
                                               std::int64_t nodeId, std::string_view file) {
  if (st.columnIsNull(first)) return std::nullopt;
  FeatureBlob b;
  b.count = static_cast<int>(st.columnInt64(first));
  b.extractor = st.columnText(first + 1);
  b.descriptorType = descriptorTypeFromName(st.columnText(first + 2));
  b.descriptorCols = static_cast<int>(st.columnInt64(first + 3));
  b.keypoints = st.columnBlob(first + 4);
  b.descriptors = st.columnBlob(first + 5);
  checkStoredFeatures(b, static_cast<std::uint32_t>(st.columnInt64(first + 6)),
                      static_cast<std::uint32_t>(st.columnInt64(first + 7)), viewId, nodeId, file);
  return b;
}

void insertFeatures(Database& db, std::int64_t viewId, const FeatureBlob& blob) {
  db.prepare(
        "INSERT INTO features(view_id, count, extractor, descriptor_type, descriptor_cols, "
        "keypoints, descriptors, keypoints_crc32, descriptors_crc32) "
        "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)")
      .bind(1, viewId)
      .bind(2, blob.count)
      .bind(3, blob.extractor)
      .bind(4, descriptorTypeName(blob.descriptorType))
      .bind(5, blob.descriptorCols)
      .bindBlob(6, blob.keypoints)
      .bindBlob(7, blob.descriptors)
      .bind(8, static_cast<std::int64_t>(crc32Of(blob.keypoints)))
      .bind(9, static_cast<std::int64_t>(crc32Of(blob.descriptors)))
      .run();
}

}  // namespace visnav::store::detail
