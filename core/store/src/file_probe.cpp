// Decide whether an existing file is a VisNav database we may open, before opening it for
// writing. Everything here is read-only: a refused file stays byte-identical, with its mtime,
// and no -wal/-shm files appear next to it.

#include <array>
#include <cstdio>
#include <fstream>
#include <string>

#include "sqlite_util.h"
#include "visnav/store/database.h"

namespace visnav::store::detail {
namespace {

constexpr std::string_view kSqliteMagic{"SQLite format 3\0", 16};

std::string hex(std::int32_t value) {
  std::array<char, 16> text{};
  std::snprintf(text.data(), text.size(), "0x%08X", static_cast<unsigned>(value));
  return text.data();
}

/// SQLite's URI syntax, so that mode=ro and immutable=1 can be given; every byte outside the
/// unreserved set is percent-encoded ('?', '#' and '%' in a file name stay part of the path).
std::string fileUri(const std::filesystem::path& file, bool immutable) {
  std::string uri = "file://";
  for (unsigned char c : file.string()) {
    const bool plain = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                       c == '/' || c == '.' || c == '-' || c == '_' || c == '~';
    if (plain) {
      uri += static_cast<char>(c);
    } else {
      std::array<char, 4> esc{};
      std::snprintf(esc.data(), esc.size(), "%%%02X", c);
      uri += esc.data();
    }
  }
  uri += "?mode=ro";
  if (immutable) uri += "&immutable=1";
  return uri;
}

[[noreturn]] void refuseNotSqlite(const std::filesystem::path& file) {
  throw StoreError("VisNav database " + file.string() +
                   ": this file is not a VisNav database (it is not a SQLite database at all); "
                   "it was left untouched. Open a VisNav database or choose a new file name");
}

[[noreturn]] void refuseDamaged(const std::filesystem::path& file, const std::string& detail) {
  throw StoreError("VisNav database " + file.string() + " is damaged (" + detail +
                   "); it was left untouched. Restore it from a backup (such as a \"" +
                   file.filename().string() +
                   ".v<N>.bak\" file next to it) or open another database");
}

}  // namespace

FileIdentity checkIdentity(sqlite3* db, const std::filesystem::path& file, int knownVersion) {
  FileIdentity id;
  id.applicationId = static_cast<std::int32_t>(queryInt(db, "PRAGMA application_id"));
  id.schemaVersion = static_cast<int>(queryInt(db, "PRAGMA user_version"));
  id.objects = queryInt(db, "SELECT count(*) FROM sqlite_master");
  if (id.blank()) return id;
  if (id.applicationId != Database::kApplicationId) {
    throw StoreError("VisNav database " + file.string() +
                     ": this file is a SQLite database of another application (application_id " +
                     hex(id.applicationId) + ", VisNav uses " + hex(Database::kApplicationId) +
                     "); it was left untouched. Open a VisNav database or choose a new file name");
  }
  if (id.schemaVersion > knownVersion) {
    throw StoreError("VisNav database " + file.string() +
                     " was written by a newer VisNav (schema " + std::to_string(id.schemaVersion) +
                     ", this build knows " + std::to_string(knownVersion) +
                     "); it was left untouched. Upgrade VisNav or open another database");
  }
  if (id.schemaVersion < 0) refuseDamaged(file, "negative schema version");
  return id;
}

FileIdentity probeExistingFile(const std::filesystem::path& file, int knownVersion) {
  // The header first, without SQLite: a text file or random bytes never reach the library.
  std::array<char, 100> header{};
  {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
      throw StoreError("VisNav database " + file.string() +
                       ": cannot read the file; check that it exists and you may read it");
    }
    in.read(header.data(), header.size());
    if (in.gcount() < static_cast<std::streamsize>(header.size()) ||
        std::string_view(header.data(), kSqliteMagic.size()) != kSqliteMagic) {
      refuseNotSqlite(file);
    }
  }

  // Without a -wal file the main file holds every committed transaction, and immutable=1 makes
  // SQLite read it without locks or creating -wal/-shm (plain mode=ro on a WAL database leaves
  // both behind). With a -wal file (database in use, or an unclean shutdown) it must be read.
  std::error_code ec;
  const bool walPresent = std::filesystem::exists(file.string() + "-wal", ec);
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(fileUri(file, !walPresent).c_str(), &raw,
                                 SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr);
  Connection db(raw);
  if (rc != SQLITE_OK) throwSqlite(db.get(), "cannot open the file for reading");
  sqlite3_extended_result_codes(db.get(), 1);

  FileIdentity id;
  try {
    id = checkIdentity(db.get(), file, knownVersion);
  } catch (const StoreError&) {
    const int code = sqlite3_errcode(db.get()) & 0xff;  // primary code
    if (code == SQLITE_NOTADB) refuseNotSqlite(file);
    if (code == SQLITE_CORRUPT) refuseDamaged(file, sqlite3_errmsg(db.get()));
    throw;
  }
  if (id.blank()) return id;

  // PRAGMA quick_check: b-tree structure, page accounting, record format; O(size of file).
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db.get(), "PRAGMA quick_check(3)", -1, &st, nullptr) != SQLITE_OK) {
    refuseDamaged(file, sqlite3_errmsg(db.get()));
  }
  std::string problems;
  int step = SQLITE_ROW;
  while ((step = sqlite3_step(st)) == SQLITE_ROW) {
    const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(st, 0));
    std::string line = text ? text : "";
    if (line == "ok") continue;
    // Rows may hold several lines and a "*** in database main ***" banner.
    if (const auto banner = line.find("***\n"); line.starts_with("***") && banner != line.npos)
      line.erase(0, banner + 4);
    for (auto nl = line.find('\n'); nl != line.npos; nl = line.find('\n'))
      line.replace(nl, 1, "; ");
    problems += (problems.empty() ? "" : "; ") + line;
  }
  if (step != SQLITE_DONE && problems.empty()) problems = sqlite3_errmsg(db.get());
  sqlite3_finalize(st);
  if (!problems.empty()) refuseDamaged(file, "quick_check: " + problems);
  return id;
}

}  // namespace visnav::store::detail
