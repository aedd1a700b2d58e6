// Database::open: refuse what is not ours without touching it, then open read-write, set the
// connection up (WAL, synchronous=FULL, foreign keys) and create or migrate the schema.

#include "visnav/store/database.h"

#include <utility>

#include "migrate.h"
#include "sqlite_util.h"

namespace visnav::store {
namespace {

namespace fs = std::filesystem;

enum class Found { Missing, Blank, Existing };

std::string dbName(const fs::path& file) {
  return "VisNav database " + file.string();
}

void removeQuietly(const fs::path& file) {
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm", "-journal"})
    fs::remove(file.string() + suffix, ec);
}

/// busy_timeout, WAL, synchronous=FULL; foreign keys stay OFF until the schema is current.
void configure(sqlite3* db) {
  sqlite3_extended_result_codes(db, 1);
  sqlite3_busy_timeout(db, Database::kBusyTimeoutMs);
  const std::string mode = detail::queryText(db, "PRAGMA journal_mode = WAL");
  if (mode != "wal") {
    throw StoreError(dbName(detail::fileOf(db)) +
                     ": cannot use write-ahead logging (journal mode "
                     "stays \"" +
                     mode + "\"); keep the database on a local file system");
  }
  detail::exec(db, "PRAGMA synchronous = FULL", "cannot set synchronous = FULL");
  detail::exec(db, "PRAGMA foreign_keys = OFF", "cannot set foreign_keys");
}

}  // namespace

Database Database::open(const fs::path& path, OpenMode mode) {
  return open(path, mode, schemaMigrations());
}

Database Database::open(const fs::path& path, OpenMode mode,
                        const std::vector<Migration>& migrations) {
  detail::validateMigrations(migrations);
  const int known = migrations.back().toVersion;
  if (path.empty()) throw StoreError("VisNav database: no file name given");
  std::error_code ec;
  const fs::path file = fs::absolute(path, ec).lexically_normal();
  if (ec) throw StoreError(dbName(path) + ": " + ec.message());

  // 1. Look before writing anything.
  Found found = Found::Missing;
  const auto status = fs::status(file, ec);
  if (fs::exists(status)) {
    if (!fs::is_regular_file(status)) {
      throw StoreError(dbName(file) + " is not a regular file (a folder?); choose a file name");
    }
    found = fs::file_size(file, ec) == 0 || detail::probeExistingFile(file, known).blank()
                ? Found::Blank
                : Found::Existing;
  }
  if (found != Found::Existing && mode == OpenMode::MustExist) {
    throw StoreError(dbName(file) + (found == Found::Missing ? " does not exist" : " is empty") +
                     "; check the file name, or let VisNav create a new database");
  }
  if (found == Found::Missing) {
    fs::create_directories(file.parent_path(), ec);
    if (ec) {
      throw StoreError(dbName(file) + ": cannot create the folder " + file.parent_path().string() +
                       " (" + ec.message() + ")");
    }
  }

  // 2. Open for writing. A file we created and could not initialise is removed again.
  sqlite3* raw = nullptr;
  const int flags = SQLITE_OPEN_READWRITE | (found == Found::Missing ? SQLITE_OPEN_CREATE : 0);
  const int rc = sqlite3_open_v2(file.c_str(), &raw, flags, nullptr);
  detail::Connection db(raw);
  try {
    if (rc != SQLITE_OK) detail::throwSqlite(db.get(), "cannot open the file for writing");
    // SQLite falls back to read-only when the file cannot be opened for writing; VisNav writes
    // (WAL, migrations, captures), so refuse before anything touches the file.
    if (sqlite3_db_readonly(db.get(), "main") == 1) {
      throw StoreError(dbName(file) +
                           " is read-only (no write permission, an immutable file or a read-only "
                           "file system); it was left untouched. Make it writable or copy it "
                           "somewhere writable",
                       SQLITE_READONLY);
    }
    configure(db.get());
    if (found == Found::Existing) {
      // Checked again on this connection: the file may have changed since the probe.
      const auto id = detail::checkIdentity(db.get(), file, known);
      if (id.schemaVersion < known) detail::migrate(db.get(), id.schemaVersion, migrations);
    } else {
      detail::createSchema(db.get(), migrations);
    }
    detail::exec(db.get(), "PRAGMA foreign_keys = ON", "cannot enable foreign keys");
  } catch (...) {
    db.reset();
    if (found == Found::Missing) removeQuietly(file);
    throw;
  }
  return Database(db.release(), file);
}

Database::~Database() {
  sqlite3_close_v2(db_);
}

Database::Database(Database&& other) noexcept
    : db_(std::exchange(other.db_, nullptr)), path_(std::move(other.path_)) {}

Database& Database::operator=(Database&& other) noexcept {
  if (this != &other) {
    sqlite3_close_v2(db_);
    db_ = std::exchange(other.db_, nullptr);
    path_ = std::move(other.path_);
  }
  return *this;
}

sqlite3* Database::connection() const {
  if (!db_) throw StoreError("VisNav database: used after it was moved from");
  return db_;
}

int Database::schemaVersion() const {
  return static_cast<int>(detail::queryInt(connection(), "PRAGMA user_version"));
}

Statement Database::prepare(std::string_view sql) const {
  return Statement(connection(), sql);
}

Transaction Database::beginTransaction() {
  return Transaction(connection());
}

void Database::exec(std::string_view sql) {
  detail::exec(connection(), sql, "cannot run SQL");
}

}  // namespace visnav::store
