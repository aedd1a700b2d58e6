#pragma once
// Internal: schema creation and forward migration on an open read-write connection.

#include <sqlite3.h>

#include <filesystem>
#include <vector>

#include "visnav/store/migration.h"

namespace visnav::store::detail {

/// Throws StoreError unless the steps are numbered 1, 2, 3, ... in order.
void validateMigrations(const std::vector<Migration>& migrations);

/// A blank file gets every step, application_id, user_version and the meta rows, all in one
/// transaction: either a complete database or nothing.
void createSchema(sqlite3* db, const std::vector<Migration>& migrations);

/// Back up (online backup API) to "<file>.v<fromVersion>.bak", then run the missing steps,
/// each in its own transaction. Returns the backup's path. Foreign keys must be OFF.
std::filesystem::path migrate(sqlite3* db, int fromVersion,
                              const std::vector<Migration>& migrations);

}  // namespace visnav::store::detail
