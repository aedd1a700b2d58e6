#include "sqlite_util.h"

#include "visnav/store/store_error.h"

namespace visnav::store::detail {

std::string fileOf(sqlite3* db) {
  const char* name = db ? sqlite3_db_filename(db, "main") : nullptr;
  return name && *name ? name : "(unknown file)";
}

void throwSqlite(sqlite3* db, std::string_view what) {
  std::string message = "VisNav database " + fileOf(db) + ": " + std::string(what);
  const int code = db ? sqlite3_extended_errcode(db) : 0;
  if (db) {
    message += ": ";
    message += sqlite3_errmsg(db);
    message += " (SQLite error " + std::to_string(sqlite3_extended_errcode(db)) + ")";
  }
  throw StoreError(message, code);
}

std::optional<std::string> tryExec(sqlite3* db, std::string_view sql) {
  char* error = nullptr;
  const std::string text(sql);
  if (sqlite3_exec(db, text.c_str(), nullptr, nullptr, &error) == SQLITE_OK) return std::nullopt;
  std::string message = error ? error : sqlite3_errmsg(db);
  sqlite3_free(error);
  return message;
}

void exec(sqlite3* db, std::string_view sql, std::string_view what) {
  if (auto error = tryExec(db, sql)) {
    throw StoreError("VisNav database " + fileOf(db) + ": " + std::string(what) + ": " + *error,
                     sqlite3_extended_errcode(db));
  }
}

namespace {

struct StatementFinalizer {
  void operator()(sqlite3_stmt* st) const { sqlite3_finalize(st); }
};

/// Prepare and step once; the statement positioned on its first row.
std::unique_ptr<sqlite3_stmt, StatementFinalizer> firstRow(sqlite3* db, std::string_view sql) {
  sqlite3_stmt* raw = nullptr;
  if (sqlite3_prepare_v2(db, sql.data(), static_cast<int>(sql.size()), &raw, nullptr) !=
      SQLITE_OK) {
    throwSqlite(db, "cannot run \"" + std::string(sql) + "\"");
  }
  std::unique_ptr<sqlite3_stmt, StatementFinalizer> st(raw);
  if (sqlite3_step(st.get()) != SQLITE_ROW)
    throwSqlite(db, "no result from \"" + std::string(sql) + "\"");
  return st;
}

}  // namespace

std::int64_t queryInt(sqlite3* db, std::string_view sql) {
  return sqlite3_column_int64(firstRow(db, sql).get(), 0);
}

std::string queryText(sqlite3* db, std::string_view sql) {
  auto st = firstRow(db, sql);
  const auto* text = sqlite3_column_text(st.get(), 0);
  return text ? reinterpret_cast<const char*>(text) : "";
}

}  // namespace visnav::store::detail
