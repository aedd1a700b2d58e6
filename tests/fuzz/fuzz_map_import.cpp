// libFuzzer target: map import (core/store/map_exchange). Any input must be imported whole or
// refused with a StoreError, and a refused file must leave the target database unchanged.
#include <cstdint>
#include <cstdlib>
#include <optional>

#include "scratch_file.h"
#include "visnav/store/database.h"
#include "visnav/store/map_exchange.h"

namespace {

std::int64_t count(const visnav::store::Database& db, const char* table) {
  auto st = db.prepare(std::string("SELECT count(*) FROM ") + table);
  st.step();
  return st.columnInt64(0);
}

/// The target starts empty again after this many imported maps: every success adds one, and a
/// target grown to thousands of maps made each execution slower the longer a run went.
constexpr std::int64_t kMapsBeforeReset = 32;

void openEmpty(std::optional<visnav::store::Database>& db, const std::filesystem::path& path) {
  db.reset();
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm"})
    std::filesystem::remove(path.string() + suffix, ec);
  db.emplace(visnav::store::Database::open(path));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::ScratchFile file(".visnav-map");
  static fuzz::ScratchFile target(".db");
  static std::optional<visnav::store::Database> db;
  if (!db || count(*db, "maps") >= kMapsBeforeReset) openEmpty(db, target.path());
  const auto maps = count(*db, "maps"), nodes = count(*db, "nodes"), views = count(*db, "views");
  try {
    const auto imported = visnav::store::importMap(*db, file.write(data, size));
    if (count(*db, "maps") != maps + 1) std::abort();  // a success adds exactly one map
    if (count(*db, "nodes") != nodes + imported.counts.nodes) std::abort();
  } catch (const visnav::store::StoreError&) {
    if (count(*db, "maps") != maps || count(*db, "nodes") != nodes || count(*db, "views") != views)
      std::abort();  // a refused file changed the target
  }
  return 0;
}
