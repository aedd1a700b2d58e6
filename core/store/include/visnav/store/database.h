#pragma once
// The VisNav database: one SQLite file in WAL mode with synchronous=FULL and foreign keys on.
// Opening refuses, without modifying it, any file that is not a SQLite database, belongs to
// another application (PRAGMA application_id), was written by a newer VisNav (PRAGMA
// user_version above what this build knows), fails PRAGMA quick_check or cannot be written
// (read-only file or file system). A new or empty file
// gets the whole schema in one transaction; an older one is backed up to "<name>.v<old>.bak"
// and migrated forward (see migration.h). quick_check reads the whole file (its structure,
// not every value), so opening a large database takes a moment.
//
// One Database is one connection: use it from one thread at a time. The writer thread and the
// UI each open their own (WAL lets readers run while the writer writes).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "visnav/store/default_path.h"
#include "visnav/store/migration.h"
#include "visnav/store/statement.h"
#include "visnav/store/store_error.h"

struct sqlite3;

namespace visnav::store {

enum class OpenMode {
  CreateIfMissing,  ///< create the file (and its directories) when it does not exist
  MustExist,        ///< a missing or empty file is an error
};

enum class EventLevel { Info, Warning, Fault };

/// "info", "warning", "fault": the spelling stored in events.level.
std::string_view levelName(EventLevel level);
/// Inverse of levelName; throws StoreError on anything else.
EventLevel levelFromName(std::string_view text);

/// One row of the engine's event log.
struct Event {
  std::int64_t id = 0;
  std::int64_t timeNs = 0;  ///< engine clock, nanoseconds since its epoch (docs/frames.md)
  EventLevel level = EventLevel::Info;
  std::string source;  ///< e.g. "engine", "plugin:sim-osg"
  std::string message;
};

class Database {
 public:
  /// PRAGMA application_id of every VisNav database: 'VSNV'.
  static constexpr std::int32_t kApplicationId = 0x56534E56;
  /// Milliseconds a statement waits for another connection's lock before failing.
  static constexpr int kBusyTimeoutMs = 5000;

  /// Open (and create or migrate) the database at `path` with this build's migrations.
  static Database open(const std::filesystem::path& path,
                       OpenMode mode = OpenMode::CreateIfMissing);
  /// Same with an explicit migration list (tests use it to exercise backup + migration).
  static Database open(const std::filesystem::path& path, OpenMode mode,
                       const std::vector<Migration>& migrations);

  ~Database();
  Database(Database&& other) noexcept;
  Database& operator=(Database&& other) noexcept;
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  /// Absolute path of the database file.
  const std::filesystem::path& path() const { return path_; }
  /// PRAGMA user_version, read from the file.
  int schemaVersion() const;

  /// Value of a meta row ("created_by", "created_at", ...), nullopt when absent.
  std::optional<std::string> meta(std::string_view key) const;
  void setMeta(std::string_view key, std::string_view value);

  /// Append to the event log (committed at once); returns the new row id.
  std::int64_t appendEvent(std::int64_t timeNs, EventLevel level, std::string_view source,
                           std::string_view message);
  /// The latest `limit` events, oldest first.
  std::vector<Event> events(std::size_t limit) const;

  /// Helpers for repositories built on top of this class. prepare() is const because preparing
  /// changes nothing; what the statement then does is up to the caller.
  Statement prepare(std::string_view sql) const;
  Transaction beginTransaction();
  /// Run one or more SQL statements that return no rows.
  void exec(std::string_view sql);

  /// The raw connection, for what the helpers do not cover. Owned by this object.
  sqlite3* handle() const { return db_; }

 private:
  Database(sqlite3* db, std::filesystem::path path) : db_(db), path_(std::move(path)) {}
  /// The connection, or StoreError for a moved-from Database.
  sqlite3* connection() const;

  sqlite3* db_ = nullptr;
  std::filesystem::path path_;
};

}  // namespace visnav::store
