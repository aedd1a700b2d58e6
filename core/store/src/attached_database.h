#pragma once
// Internal: another database file ATTACHed to a connection for the lifetime of this object
// (map export and import copy rows between the two with INSERT ... SELECT).

#include <filesystem>
#include <string>

#include "visnav/store/database.h"

namespace visnav::store::detail {

class AttachedDatabase {
 public:
  /// ATTACH `file` AS `alias`; must not be called inside a transaction.
  AttachedDatabase(Database& db, const std::filesystem::path& file, std::string alias);
  ~AttachedDatabase();  ///< DETACH (every statement on it must be finished)
  AttachedDatabase(const AttachedDatabase&) = delete;
  AttachedDatabase& operator=(const AttachedDatabase&) = delete;

  const std::string& alias() const { return alias_; }

 private:
  Database& db_;
  std::string alias_;
};

}  // namespace visnav::store::detail
