#include "visnav/store/statement.h"

#include <cstring>
#include <utility>

#include "sqlite_util.h"
#include "visnav/store/store_error.h"

namespace visnav::store {

Statement::Statement(sqlite3* db, std::string_view sql) : db_(db) {
  const char* tail = nullptr;
  if (sqlite3_prepare_v2(db, sql.data(), static_cast<int>(sql.size()), &stmt_, &tail) !=
      SQLITE_OK) {
    detail::throwSqlite(db, "cannot prepare \"" + std::string(sql) + "\"");
  }
  const std::string_view rest(tail, sql.data() + sql.size() - tail);
  if (!stmt_ || rest.find_first_not_of(" \t\r\n;") != std::string_view::npos) {
    sqlite3_finalize(stmt_);
    stmt_ = nullptr;
    throw StoreError("VisNav database " + detail::fileOf(db) +
                     ": a Statement holds exactly one SQL statement, got \"" + std::string(sql) +
                     "\" (use Database::exec for scripts)");
  }
}

Statement::~Statement() {
  sqlite3_finalize(stmt_);
}

Statement::Statement(Statement&& other) noexcept
    : db_(std::exchange(other.db_, nullptr)), stmt_(std::exchange(other.stmt_, nullptr)) {}

Statement& Statement::operator=(Statement&& other) noexcept {
  if (this != &other) {
    sqlite3_finalize(stmt_);
    db_ = std::exchange(other.db_, nullptr);
    stmt_ = std::exchange(other.stmt_, nullptr);
  }
  return *this;
}

void Statement::fail(std::string_view what) const {
  const char* sql = stmt_ ? sqlite3_sql(stmt_) : nullptr;
  detail::throwSqlite(db_, std::string(what) + " in \"" + (sql ? sql : "") + "\"");
}

Statement& Statement::bind(int index, std::int64_t value) {
  if (sqlite3_bind_int64(stmt_, index, value) != SQLITE_OK) fail("cannot bind parameter");
  return *this;
}

Statement& Statement::bind(int index, double value) {
  if (sqlite3_bind_double(stmt_, index, value) != SQLITE_OK) fail("cannot bind parameter");
  return *this;
}

Statement& Statement::bind(int index, std::string_view text) {
  // An empty string_view may have a null data(): still text, not NULL.
  const char* data = text.data() ? text.data() : "";
  if (sqlite3_bind_text64(stmt_, index, data, text.size(), SQLITE_TRANSIENT, SQLITE_UTF8) !=
      SQLITE_OK) {
    fail("cannot bind parameter");
  }
  return *this;
}

Statement& Statement::bindBlob(int index, std::span<const std::byte> bytes) {
  // A zero-length blob must still be a blob, not NULL: give SQLite a non-null pointer.
  static constexpr std::byte kEmpty{};
  const void* data = bytes.empty() ? &kEmpty : bytes.data();
  if (sqlite3_bind_blob64(stmt_, index, data, bytes.size(), SQLITE_TRANSIENT) != SQLITE_OK) {
    fail("cannot bind parameter");
  }
  return *this;
}

Statement& Statement::bindNull(int index) {
  if (sqlite3_bind_null(stmt_, index) != SQLITE_OK) fail("cannot bind parameter");
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  fail("cannot execute");
}

void Statement::run() {
  while (step()) {
  }
}

void Statement::reset() {
  sqlite3_reset(stmt_);  // returns the last step's error, already reported by step()
  sqlite3_clear_bindings(stmt_);
}

int Statement::columnCount() const {
  return sqlite3_data_count(stmt_);
}

bool Statement::columnIsNull(int column) const {
  return sqlite3_column_type(stmt_, column) == SQLITE_NULL;
}

std::int64_t Statement::columnInt64(int column) const {
  return sqlite3_column_int64(stmt_, column);
}

double Statement::columnDouble(int column) const {
  return sqlite3_column_double(stmt_, column);
}

std::string Statement::columnText(int column) const {
  const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, column));
  return text ? std::string(text, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column)))
              : std::string();
}

std::vector<std::byte> Statement::columnBlob(int column) const {
  const auto* data = static_cast<const std::byte*>(sqlite3_column_blob(stmt_, column));
  const auto size = static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column));
  if (!data || size == 0) return {};
  return std::vector<std::byte>(data, data + size);  // one copy, no zero-fill first
}

Transaction::Transaction(sqlite3* db) : db_(db) {
  detail::exec(db, "BEGIN IMMEDIATE", "cannot start a write transaction");
}

Transaction::~Transaction() {
  if (db_) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
}

Transaction::Transaction(Transaction&& other) noexcept : db_(std::exchange(other.db_, nullptr)) {}

void Transaction::commit() {
  if (!db_) throw StoreError("VisNav database: commit() of a transaction that is already over");
  detail::exec(db_, "COMMIT", "cannot commit");
  db_ = nullptr;
}

}  // namespace visnav::store
