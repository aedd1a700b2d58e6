#pragma once
// The exception types of visnav::store. A message names the database file (and the row or field
// where there is one), says what is wrong and what the user can do about it; SQLite's own
// message is appended where there is one.

#include <cstdint>
#include <stdexcept>
#include <string>

namespace visnav::store {

class StoreError : public std::runtime_error {
 public:
  explicit StoreError(const std::string& message, int sqliteCode = 0)
      : std::runtime_error(message), sqliteCode_(sqliteCode) {}
  /// SQLite's extended result code when SQLite reported the failure, else 0. The primary code
  /// (sqliteCode() & 0xff) tells disk full (SQLITE_FULL) and read-only (SQLITE_READONLY) apart.
  int sqliteCode() const { return sqliteCode_; }

 private:
  int sqliteCode_ = 0;
};

/// A stored feature blob that fails its length or checksum check. Names the view, the node (or
/// object set) it belongs to and the field; the node can then be marked damaged
/// (MapRepository::markDamaged) instead of being used.
class FeatureBlobError : public StoreError {
 public:
  FeatureBlobError(const std::string& message, std::int64_t viewId, std::int64_t nodeId,
                   std::string field)
      : StoreError(message), viewId_(viewId), nodeId_(nodeId), field_(std::move(field)) {}
  std::int64_t viewId() const { return viewId_; }
  std::int64_t nodeId() const { return nodeId_; }  ///< 0 for a view of an object set
  /// "keypoints" or "descriptors".
  const std::string& field() const { return field_; }

 private:
  std::int64_t viewId_ = 0;
  std::int64_t nodeId_ = 0;
  std::string field_;
};

}  // namespace visnav::store
