#pragma once
// Thin RAII wrappers over sqlite3_stmt and a write transaction, so repositories built on
// Database never call the SQLite C API by hand. Every failure throws StoreError naming the file.
//
//   auto st = db.prepare("INSERT INTO events(time_ns, level) VALUES (?1, ?2)");
//   st.bind(1, t).bind(2, "info").run();
//
//   auto q = db.prepare("SELECT id, message FROM events WHERE id > ?1");
//   q.bind(1, lastId);
//   while (q.step()) use(q.columnInt64(0), q.columnText(1));

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace visnav::store {

/// A prepared statement. Parameters are 1-based (SQLite's ?NNN), columns 0-based.
/// Move-only; must not outlive the Database that prepared it.
class Statement {
 public:
  Statement(sqlite3* db, std::string_view sql);
  ~Statement();
  Statement(Statement&& other) noexcept;
  Statement& operator=(Statement&& other) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int index, std::int64_t value);
  template <std::integral T>
  Statement& bind(int index, T value) {
    return bind(index, static_cast<std::int64_t>(value));
  }
  Statement& bind(int index, double value);
  Statement& bind(int index, std::string_view text);  ///< copied (SQLITE_TRANSIENT)
  Statement& bind(int index, const char* text) {      ///< nullptr binds NULL
    return text ? bind(index, std::string_view(text)) : bindNull(index);
  }
  Statement& bindBlob(int index, std::span<const std::byte> bytes);  ///< copied
  Statement& bindNull(int index);
  template <typename T>
  Statement& bind(int index, const std::optional<T>& value) {
    return value ? bind(index, *value) : bindNull(index);
  }

  /// Advance: true when a row is available, false when the statement has finished.
  bool step();
  /// Step to completion, for statements that return no rows (INSERT, UPDATE, DDL).
  void run();
  /// Reset so the statement can run again; clears the bindings too.
  void reset();

  int columnCount() const;
  bool columnIsNull(int column) const;
  std::int64_t columnInt64(int column) const;
  double columnDouble(int column) const;
  std::string columnText(int column) const;  ///< NULL reads as ""
  std::vector<std::byte> columnBlob(int column) const;

 private:
  [[noreturn]] void fail(std::string_view what) const;

  sqlite3* db_ = nullptr;
  sqlite3_stmt* stmt_ = nullptr;
};

/// BEGIN IMMEDIATE on construction (takes the write lock up front, so a WAL reader never has
/// to upgrade and hit SQLITE_BUSY mid-transaction); ROLLBACK in the destructor unless
/// commit() was called. Not nestable.
class Transaction {
 public:
  explicit Transaction(sqlite3* db);
  ~Transaction();
  Transaction(Transaction&& other) noexcept;
  Transaction& operator=(Transaction&&) = delete;
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;

  void commit();

 private:
  sqlite3* db_ = nullptr;
};

}  // namespace visnav::store
