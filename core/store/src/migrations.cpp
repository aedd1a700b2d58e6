// The schema of the VisNav database, as the ordered list of forward migrations.
//
// To change the schema, APPEND a step: { N + 1, "what it adds", R"sql( ... )sql" }. Never edit
// a step that has shipped: databases in the field are already past it. A step runs inside a
// transaction with foreign_keys OFF and is followed by PRAGMA foreign_key_check, so it may
// rebuild a table the way https://sqlite.org/lang_altertable.html#otheralter describes
// (CREATE new_x; INSERT INTO new_x SELECT ...; DROP TABLE x; ALTER TABLE new_x RENAME TO x).
// Do not put BEGIN/COMMIT or PRAGMA user_version in a step; the runner does both.
// tests/store checks that a new database and a migrated one end up with the same schema.

#include "visnav/store/migration.h"

namespace visnav::store {

std::vector<Migration> schemaMigrations() {
  return {
      {1, "meta and event log", R"sql(
CREATE TABLE meta(
  key   TEXT PRIMARY KEY,
  value TEXT NOT NULL
);
CREATE TABLE events(
  id      INTEGER PRIMARY KEY,
  time_ns INTEGER NOT NULL,
  level   TEXT NOT NULL CHECK(level IN ('info', 'warning', 'fault')),
  source  TEXT NOT NULL,
  message TEXT NOT NULL
);
)sql"},
      // {2, "...", R"sql( ... )sql"},
  };
}

int currentSchemaVersion() {
  return static_cast<int>(schemaMigrations().size());
}

}  // namespace visnav::store
