#pragma once
// Internal: reading and writing view and feature rows.

#include <optional>
#include <string_view>

#include "visnav/store/database.h"
#include "visnav/store/view_records.h"

namespace visnav::store::detail {

/// The view columns readView expects (alias v), kViewColumnCount of them.
inline constexpr std::string_view kViewColumns =
    "v.id, ifnull(v.node_id, 0), ifnull(v.object_set_id, 0), v.camera, v.pan, v.tilt, v.fx, "
    "v.fy, v.cx, v.cy, v.width, v.height, v.distortion, v.created_at, v.image_format";
inline constexpr int kViewColumnCount = 15;
/// The feature columns readCheckedFeatures expects (alias f; NULL count: no features).
inline constexpr std::string_view kFeatureColumns =
    "f.count, f.extractor, f.descriptor_type, f.descriptor_cols, f.keypoints, f.descriptors, "
    "f.keypoints_crc32, f.descriptors_crc32";

/// A view without image and features.
ViewRecord readView(const Statement& st, std::string_view file);
/// The features at columns first.. first+7, checked (FeatureBlobError); nullopt if NULL.
std::optional<FeatureBlob> readCheckedFeatures(const Statement& st, int first, std::int64_t viewId,
                                               std::int64_t nodeId, std::string_view file);
/// INSERT the features row of `viewId` with the blobs' CRC-32.
void insertFeatures(Database& db, std::int64_t viewId, const FeatureBlob& blob);

}  // namespace visnav::store::detail
