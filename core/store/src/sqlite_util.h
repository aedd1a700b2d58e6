#pragma once
// Internal helpers shared by the store's .cpp files (not installed, not part of the API).

#include <sqlite3.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace visnav::store::detail {

struct ConnectionCloser {
  void operator()(sqlite3* db) const { sqlite3_close_v2(db); }
};
/// Owns a connection until it is handed to a Database.
using Connection = std::unique_ptr<sqlite3, ConnectionCloser>;

/// The file a connection has open ("main"), for messages.
std::string fileOf(sqlite3* db);

/// "VisNav database <file>: <what>: <sqlite message>" as a StoreError.
[[noreturn]] void throwSqlite(sqlite3* db, std::string_view what);

/// Run SQL that returns no rows; the error message on failure, nullopt on success.
std::optional<std::string> tryExec(sqlite3* db, std::string_view sql);
/// Same, throwing StoreError (context `what`).
void exec(sqlite3* db, std::string_view sql, std::string_view what);

/// First column of the first row of a query (e.g. "PRAGMA user_version").
std::int64_t queryInt(sqlite3* db, std::string_view sql);
std::string queryText(sqlite3* db, std::string_view sql);

/// What is in a file that exists and is not empty, as read without modifying it.
struct FileIdentity {
  std::int32_t applicationId = 0;
  int schemaVersion = 0;     ///< PRAGMA user_version
  std::int64_t objects = 0;  ///< rows of sqlite_master (tables, indexes, ...)
  /// A SQLite file with nothing in it (no schema, no ids): safe to initialise as new.
  bool blank() const { return applicationId == 0 && schemaVersion == 0 && objects == 0; }
};

/// Read the identity of `file` on `db` and refuse (StoreError) a foreign or newer database.
FileIdentity checkIdentity(sqlite3* db, const std::filesystem::path& file, int knownVersion);

/// Open `file` (exists, not empty) read-only without creating -wal/-shm files and check it:
/// SQLite header, application_id, user_version <= knownVersion, PRAGMA quick_check. Refuses
/// with StoreError, leaving the file untouched.
FileIdentity probeExistingFile(const std::filesystem::path& file, int knownVersion);

/// Copy the open database to `target` with SQLite's online backup API (consistent snapshot
/// even in WAL mode), written to "<target>.tmp" and renamed when complete.
void backupTo(sqlite3* db, const std::filesystem::path& target);

}  // namespace visnav::store::detail
