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
      {2, "topological maps: nodes, views, features, edges, object sets, missions", R"sql(
CREATE TABLE maps(
  id         INTEGER PRIMARY KEY,
  name       TEXT NOT NULL UNIQUE CHECK(length(name) > 0),
  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  notes      TEXT NOT NULL DEFAULT ''
);
CREATE TABLE nodes(
  id            INTEGER PRIMARY KEY,
  map_id        INTEGER NOT NULL REFERENCES maps(id) ON DELETE CASCADE,
  type          TEXT NOT NULL CHECK(type IN ('room', 'door', 'corridor')),
  name          TEXT NOT NULL DEFAULT '',
  odom_x        REAL NOT NULL,
  odom_z        REAL NOT NULL,
  odom_theta    REAL NOT NULL,
  created_at    TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  damaged       INTEGER NOT NULL DEFAULT 0 CHECK(damaged IN (0, 1)),
  damage_reason TEXT NOT NULL DEFAULT ''
);
CREATE INDEX nodes_by_map ON nodes(map_id);
CREATE TABLE object_sets(
  id         INTEGER PRIMARY KEY,
  map_id     INTEGER REFERENCES maps(id) ON DELETE CASCADE,
  name       TEXT NOT NULL CHECK(length(name) > 0),
  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
);
CREATE INDEX object_sets_by_map ON object_sets(map_id);
CREATE TABLE views(
  id            INTEGER PRIMARY KEY,
  node_id       INTEGER REFERENCES nodes(id) ON DELETE CASCADE,
  object_set_id INTEGER REFERENCES object_sets(id) ON DELETE CASCADE,
  camera        TEXT NOT NULL CHECK(camera IN ('omni', 'mono')),
  pan           REAL NOT NULL DEFAULT 0,
  tilt          REAL NOT NULL DEFAULT 0,
  fx            REAL NOT NULL,
  fy            REAL NOT NULL,
  cx            REAL NOT NULL,
  cy            REAL NOT NULL,
  width         INTEGER NOT NULL CHECK(width > 0),
  height        INTEGER NOT NULL CHECK(height > 0),
  distortion    TEXT NOT NULL DEFAULT '[]'
                CHECK(json_valid(distortion) AND json_type(distortion) = 'array'),
  created_at    TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  image_format  TEXT NOT NULL CHECK(image_format IN ('none', 'png', 'jpeg')),
  image         BLOB,
  CHECK((node_id IS NULL) <> (object_set_id IS NULL)),
  CHECK((image_format = 'none') = (image IS NULL))
);
CREATE INDEX views_by_node ON views(node_id) WHERE node_id IS NOT NULL;
CREATE INDEX views_by_object_set ON views(object_set_id) WHERE object_set_id IS NOT NULL;
CREATE TABLE features(
  view_id           INTEGER PRIMARY KEY REFERENCES views(id) ON DELETE CASCADE,
  count             INTEGER NOT NULL CHECK(count >= 0),
  extractor         TEXT NOT NULL,
  descriptor_type   TEXT NOT NULL CHECK(descriptor_type IN ('u8', 'f32')),
  descriptor_cols   INTEGER NOT NULL CHECK(descriptor_cols >= 0),
  keypoints         BLOB NOT NULL,
  descriptors       BLOB NOT NULL,
  keypoints_crc32   INTEGER NOT NULL,
  descriptors_crc32 INTEGER NOT NULL
);
CREATE TABLE edges(
  id             INTEGER PRIMARY KEY,
  map_id         INTEGER NOT NULL REFERENCES maps(id) ON DELETE CASCADE,
  from_node      INTEGER NOT NULL REFERENCES nodes(id) ON DELETE CASCADE,
  to_node        INTEGER NOT NULL REFERENCES nodes(id) ON DELETE CASCADE,
  type           TEXT NOT NULL CHECK(type IN ('corridor', 'door', 'open_space')),
  behaviours     TEXT NOT NULL DEFAULT '[]'
                 CHECK(json_valid(behaviours) AND json_type(behaviours) = 'array'),
  failure_policy TEXT NOT NULL DEFAULT '{"kind":"replan"}'
                 CHECK(json_valid(failure_policy) AND json_extract(failure_policy, '$.kind')
                       IN ('retry', 'wait', 'replan', 'abort')),
  cost           REAL NOT NULL DEFAULT 1 CHECK(cost >= 0),
  created_at     TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  UNIQUE(from_node, to_node),
  CHECK(from_node <> to_node)
);
CREATE INDEX edges_by_map ON edges(map_id);
CREATE INDEX edges_by_to_node ON edges(to_node);
CREATE TRIGGER edges_stay_in_their_map BEFORE INSERT ON edges
WHEN (SELECT map_id FROM nodes WHERE id = NEW.from_node) IS NOT NEW.map_id
  OR (SELECT map_id FROM nodes WHERE id = NEW.to_node) IS NOT NEW.map_id
BEGIN
  SELECT RAISE(ABORT, 'an edge joins two nodes of its own map');
END;
CREATE TABLE missions(
  id         INTEGER PRIMARY KEY,
  map_id     INTEGER NOT NULL REFERENCES maps(id) ON DELETE CASCADE,
  name       TEXT NOT NULL CHECK(length(name) > 0),
  goal_node  INTEGER REFERENCES nodes(id) ON DELETE SET NULL,
  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  UNIQUE(map_id, name)
);
CREATE INDEX missions_by_goal ON missions(goal_node);
CREATE TABLE mission_runs(
  id         INTEGER PRIMARY KEY,
  mission_id INTEGER NOT NULL REFERENCES missions(id) ON DELETE CASCADE,
  started_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  ended_at   TEXT,
  outcome    TEXT CHECK(outcome IS NULL OR outcome IN ('succeeded', 'failed', 'aborted')),
  log        TEXT NOT NULL DEFAULT ''
);
CREATE INDEX mission_runs_by_mission ON mission_runs(mission_id);
)sql"},
      {3, "display positions of nodes (map view)", R"sql(
ALTER TABLE nodes ADD COLUMN display_x REAL;
ALTER TABLE nodes ADD COLUMN display_z REAL
  CHECK((display_x IS NULL) = (display_z IS NULL));
)sql"},
      {4, "mission run numbers (mission executor)", R"sql(
ALTER TABLE mission_runs ADD COLUMN duration_s REAL CHECK(duration_s IS NULL OR duration_s >= 0);
ALTER TABLE mission_runs ADD COLUMN distance_m REAL CHECK(distance_m IS NULL OR distance_m >= 0);
ALTER TABLE mission_runs ADD COLUMN min_ttc_s REAL;
ALTER TABLE mission_runs ADD COLUMN final_lateral_error_m REAL;
ALTER TABLE mission_runs ADD COLUMN final_heading_error_deg REAL;
ALTER TABLE mission_runs ADD COLUMN collisions INTEGER CHECK(collisions IS NULL OR collisions >= 0);
)sql"},
      {5, "view graphs of object sets (global servoing)", R"sql(
CREATE TABLE object_views(
  view_id INTEGER PRIMARY KEY REFERENCES views(id) ON DELETE CASCADE,
  name    TEXT NOT NULL DEFAULT '',
  pose    TEXT NOT NULL
          CHECK(json_valid(pose) AND json_type(pose) = 'array' AND json_array_length(pose) = 12),
  labels  BLOB
);
CREATE TABLE view_graph_edges(
  from_view INTEGER NOT NULL REFERENCES views(id) ON DELETE CASCADE,
  to_view   INTEGER NOT NULL REFERENCES views(id) ON DELETE CASCADE,
  shared    INTEGER NOT NULL CHECK(shared >= 0),
  cost      REAL NOT NULL CHECK(cost >= 0),
  PRIMARY KEY(from_view, to_view),
  CHECK(from_view <> to_view)
);
CREATE INDEX view_graph_edges_by_to_view ON view_graph_edges(to_view);
CREATE TABLE cost_models(
  object_set_id INTEGER PRIMARY KEY REFERENCES object_sets(id) ON DELETE CASCADE,
  model         TEXT NOT NULL CHECK(length(model) > 0),
  goal_view     INTEGER REFERENCES views(id) ON DELETE SET NULL,
  created_at    TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
);
)sql"},
      {6, "the gripper alignment of a mission run (mobile manipulation)", R"sql(
ALTER TABLE mission_runs ADD COLUMN alignment_object TEXT
  CHECK(alignment_object IS NULL OR length(alignment_object) > 0);
ALTER TABLE mission_runs ADD COLUMN alignment_error_mm REAL
  CHECK(alignment_error_mm IS NULL OR alignment_error_mm >= 0);
ALTER TABLE mission_runs ADD COLUMN alignment_error_deg REAL
  CHECK(alignment_error_deg IS NULL OR alignment_error_deg >= 0);
)sql"},
      {7, "where the simulated workcell of an object set stands (mobile manipulation)", R"sql(
CREATE TABLE workcell_placements(
  object_set_id INTEGER PRIMARY KEY REFERENCES object_sets(id) ON DELETE CASCADE,
  x     REAL NOT NULL,
  z     REAL NOT NULL,
  theta REAL NOT NULL
);
)sql"},
      // {8, "...", R"sql( ... )sql"},
  };
}

int currentSchemaVersion() {
  return static_cast<int>(schemaMigrations().size());
}

}  // namespace visnav::store
