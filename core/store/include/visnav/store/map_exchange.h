#pragma once
// Sharing a map between machines as one file: a standalone VisNav database (same application
// id and schema version) holding that map only, with its nodes, views, features, edges, object
// sets, missions and runs, plus meta rows "exported_map" and "exported_at".
//
// Import checks the whole file before writing anything: it must be a SQLite file, ours
// (application_id), of this schema version, pass PRAGMA integrity_check and foreign_key_check,
// hold exactly one map, have the same table definitions as this build, edges inside the map
// and every feature blob must pass its length and CRC check. Then it inserts everything with
// new ids in one transaction, under a new name ("name (2)") if the name is taken. A broken file
// is a StoreError naming it and what is wrong; the target database is not changed.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace visnav::store {

class Database;

struct MapFileCounts {
  std::int64_t nodes = 0;
  std::int64_t views = 0;
  std::int64_t features = 0;
  std::int64_t edges = 0;
  std::int64_t objectSets = 0;
  std::int64_t missions = 0;
  bool operator==(const MapFileCounts&) const = default;
};

/// Write map `mapId` of `db` to `file` (must not exist; written to "<file>.tmp", then renamed).
MapFileCounts exportMap(Database& db, std::int64_t mapId, const std::filesystem::path& file);

struct ImportedMap {
  std::int64_t mapId = 0;
  std::string name;  ///< the name it got (renamed if taken)
  MapFileCounts counts;
};

/// Import the map in `file` into `db` (see above). `name` overrides the stored name.
ImportedMap importMap(Database& db, const std::filesystem::path& file,
                      const std::optional<std::string>& name = std::nullopt);

}  // namespace visnav::store
