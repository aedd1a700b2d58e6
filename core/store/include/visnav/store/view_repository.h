#pragma once
// Views of nodes and of object reference-view sets, with their feature blobs, and the object
// sets themselves. Writes commit at once or join the caller's transaction (savepoint). Loading
// checks every feature blob (length, CRC-32): a single view throws FeatureBlobError naming the
// view and node; a whole map reports the damaged views instead, so the caller can mark their
// nodes damaged (MapRepository::markDamaged) and go on with the rest.

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "visnav/store/store_error.h"
#include "visnav/store/view_records.h"

namespace visnav::store {

class Database;

enum class WithImages { No, Yes };

/// Every node view of a map with its features; views whose blob failed the check are in
/// `damaged` instead (one entry per view).
struct MapFeatures {
  std::vector<ViewFeatures> views;  ///< by node id, then view id
  std::vector<FeatureBlobError> damaged;
};

class ViewRepository {
 public:
  explicit ViewRepository(Database& db) : db_(db) {}

  /// Add a view (and its features, if any) in one step; returns the view id. Checks that exactly
  /// one of nodeId/objectSetId is set, the image format matches the bytes' signature and the
  /// feature blob's lengths match its count (StoreError otherwise, nothing written).
  std::int64_t addView(const ViewRecord& view);
  void deleteView(std::int64_t viewId);

  /// The views of a node / an object set by id, features checked (FeatureBlobError).
  std::vector<ViewRecord> viewsOfNode(std::int64_t nodeId,
                                      WithImages images = WithImages::No) const;
  std::vector<ViewRecord> viewsOfObjectSet(std::int64_t objectSetId,
                                           WithImages images = WithImages::No) const;
  /// The features of one view (FeatureBlobError when damaged); nullopt when it has none.
  std::optional<FeatureBlob> features(std::int64_t viewId) const;
  /// Encoded image bytes of a view (empty for ImageFormat::None).
  std::vector<std::byte> image(std::int64_t viewId) const;

  /// Every node view of a map with its features, for localization: one query, no images.
  MapFeatures loadMapFeatures(std::int64_t mapId) const;

  // Object reference-view sets (Local and Global servoing). mapId 0: shared by all maps.
  std::int64_t createObjectSet(std::int64_t mapId, std::string_view name);
  std::vector<ObjectSetRecord> objectSets(std::int64_t mapId) const;
  void deleteObjectSet(std::int64_t objectSetId);

 private:
  std::vector<ViewRecord> viewsWhere(std::string_view column, std::int64_t id,
                                     WithImages images) const;

  Database& db_;
};

/// A stored blob checked against its count and CRCs; FeatureBlobError naming `viewId`/`nodeId`
/// otherwise. Used by loading and by map import.
void checkStoredFeatures(const FeatureBlob& blob, std::uint32_t keypointsCrc,
                         std::uint32_t descriptorsCrc, std::int64_t viewId, std::int64_t nodeId,
                         std::string_view file);

}  // namespace visnav::store
