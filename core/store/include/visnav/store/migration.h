#pragma once
// Forward schema migrations. Step i of the list takes a database from schema version i to
// i + 1; a new database runs every step in one transaction, an older one runs the missing
// steps (each in its own transaction) after a backup "<name>.v<old>.bak". The schema version
// is PRAGMA user_version; the list of this build lives in src/migrations.cpp.

#include <string>
#include <vector>

namespace visnav::store {

struct Migration {
  int toVersion = 0;        ///< this step migrates toVersion - 1 -> toVersion
  std::string description;  ///< for error messages, e.g. "event log"
  std::string sql;          ///< one or more statements, run with sqlite3_exec
};

/// The migrations of this build, in order (toVersion 1, 2, ...).
std::vector<Migration> schemaMigrations();

/// The schema version this build writes: schemaMigrations().size().
int currentSchemaVersion();

}  // namespace visnav::store
