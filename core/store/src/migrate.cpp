// Creating a new database and migrating an older one forward (the steps: migrations.cpp).

#include <string>

#include "migrate.h"
#include "sqlite_util.h"
#include "visnav/store/database.h"

#ifndef VISNAV_STORE_VERSION
#define VISNAV_STORE_VERSION "unknown"
#endif

namespace visnav::store::detail {
namespace {

std::string stepName(const Migration& m) {
  return "schema " + std::to_string(m.toVersion - 1) + " -> " + std::to_string(m.toVersion) + " (" +
         m.description + ")";
}

/// "<name>.v<old>.bak", or "<name>.v<old>-2.bak", ... if that exists: never overwrite a backup.
std::filesystem::path freeBackupPath(const std::filesystem::path& file, int oldVersion) {
  const std::string stem = file.string() + ".v" + std::to_string(oldVersion);
  std::filesystem::path candidate = stem + ".bak";
  std::error_code ec;
  for (int n = 2; std::filesystem::exists(candidate, ec); ++n) {
    candidate = stem + "-" + std::to_string(n) + ".bak";
  }
  return candidate;
}

}  // namespace

void validateMigrations(const std::vector<Migration>& migrations) {
  if (migrations.empty()) throw StoreError("VisNav store: the migration list is empty");
  for (std::size_t i = 0; i < migrations.size(); ++i) {
    if (migrations[i].toVersion != static_cast<int>(i) + 1) {
      throw StoreError("VisNav store: migration " + std::to_string(i) + " has toVersion " +
                       std::to_string(migrations[i].toVersion) + ", expected " +
                       std::to_string(i + 1) + " (steps must be 1, 2, 3, ... in order)");
    }
  }
}

void createSchema(sqlite3* db, const std::vector<Migration>& migrations) {
  const std::string file = fileOf(db);
  Transaction tx(db);
  // Another program may have initialised the file since we looked at it.
  if (queryInt(db, "SELECT count(*) FROM sqlite_master") != 0 ||
      queryInt(db, "PRAGMA application_id") != 0) {
    throw StoreError("VisNav database " + file +
                     ": another program changed the file while VisNav was creating it; "
                     "try again, or open another database");
  }
  for (const Migration& m : migrations) {
    if (auto error = tryExec(db, m.sql)) {
      throw StoreError("VisNav database " + file + ": creating the schema failed at " +
                       stepName(m) + ": " + *error + "; nothing was written");
    }
  }
  const auto version = std::to_string(migrations.back().toVersion);
  exec(db, "PRAGMA application_id = " + std::to_string(Database::kApplicationId),
       "cannot set application_id");
  exec(db, "PRAGMA user_version = " + version, "cannot set the schema version");
  Statement meta(db,
                 "INSERT INTO meta(key, value) VALUES ('created_by', ?1), "
                 "('created_at', strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))");
  meta.bind(1, std::string("VisNav ") + VISNAV_STORE_VERSION).run();
  tx.commit();
}

std::filesystem::path migrate(sqlite3* db, int fromVersion,
                              const std::vector<Migration>& migrations) {
  const std::string file = fileOf(db);
  const std::filesystem::path backup = freeBackupPath(file, fromVersion);
  backupTo(db, backup);

  for (std::size_t i = static_cast<std::size_t>(fromVersion); i < migrations.size(); ++i) {
    const Migration& m = migrations[i];
    const std::string unchanged =
        "; the database was left at schema " + std::to_string(m.toVersion - 1) +
        " (a copy of it at schema " + std::to_string(fromVersion) + " is in " + backup.string() +
        "). Report this with the file, or open it with the VisNav that wrote it";
    Transaction tx(db);
    if (auto error = tryExec(db, m.sql)) {
      throw StoreError("VisNav database " + file + ": migration " + stepName(m) +
                       " failed: " + *error + unchanged);
    }
    if (queryInt(db, "SELECT count(*) FROM pragma_foreign_key_check") != 0) {
      throw StoreError("VisNav database " + file + ": migration " + stepName(m) +
                       " leaves rows whose foreign keys point nowhere" + unchanged);
    }
    exec(db, "PRAGMA user_version = " + std::to_string(m.toVersion),
         "cannot set the schema version");
    tx.commit();
  }
  return backup;
}

void backupTo(sqlite3* db, const std::filesystem::path& target) {
  std::filesystem::path tmp = target;
  tmp += ".tmp";
  std::error_code ec;
  std::filesystem::remove(tmp, ec);

  sqlite3* raw = nullptr;
  const int rc =
      sqlite3_open_v2(tmp.c_str(), &raw, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  Connection dest(raw);
  auto fail = [&](const std::string& why) {
    dest.reset();
    std::filesystem::remove(tmp, ec);
    throw StoreError("VisNav database " + fileOf(db) + ": cannot write the backup " +
                     target.string() + " before migrating (" + why +
                     "); the database was not changed. Free some disk space or check the "
                     "folder's permissions");
  };
  if (rc != SQLITE_OK) fail(sqlite3_errmsg(dest.get()));
  if (auto error = tryExec(dest.get(), "PRAGMA synchronous = FULL")) fail(*error);

  sqlite3_backup* backup = sqlite3_backup_init(dest.get(), "main", db, "main");
  if (!backup) fail(sqlite3_errmsg(dest.get()));
  const int step = sqlite3_backup_step(backup, -1);
  sqlite3_backup_finish(backup);
  if (step != SQLITE_DONE) fail(sqlite3_errstr(step));
  if (sqlite3_close(dest.release()) != SQLITE_OK) fail("closing the backup failed");

  std::filesystem::rename(tmp, target, ec);
  if (ec) fail(ec.message());
}

}  // namespace visnav::store::detail
