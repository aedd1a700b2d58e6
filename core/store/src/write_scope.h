#pragma once
// Internal: the transaction of one repository write. Outside a transaction it is a
// BEGIN IMMEDIATE ... COMMIT of its own; inside the caller's transaction it is a SAVEPOINT,
// so a failing write undoes only itself and the caller decides about the rest.

#include <sqlite3.h>

#include <optional>

#include "visnav/store/statement.h"

namespace visnav::store::detail {

class WriteScope {
 public:
  explicit WriteScope(sqlite3* db);
  ~WriteScope();
  WriteScope(const WriteScope&) = delete;
  WriteScope& operator=(const WriteScope&) = delete;

  void commit();

 private:
  sqlite3* db_;
  std::optional<Transaction> own_;  ///< when no transaction was open
  bool savepoint_ = false;
  bool done_ = false;
};

}  // namespace visnav::store::detail
