#include "write_scope.h"

#include "sqlite_util.h"

namespace visnav::store::detail {

WriteScope::WriteScope(sqlite3* db) : db_(db) {
  if (sqlite3_get_autocommit(db)) {
    own_.emplace(db);
  } else {
    exec(db, "SAVEPOINT visnav_write", "cannot start a savepoint");
    savepoint_ = true;
  }
}

WriteScope::~WriteScope() {
  if (done_ || !savepoint_) return;  // own_ rolls back in its destructor
  sqlite3_exec(db_, "ROLLBACK TO visnav_write; RELEASE visnav_write", nullptr, nullptr, nullptr);
}

void WriteScope::commit() {
  if (own_) {
    own_->commit();
  } else {
    exec(db_, "RELEASE visnav_write", "cannot release a savepoint");
  }
  done_ = true;
}

}  // namespace visnav::store::detail
