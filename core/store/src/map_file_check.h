#pragma once
// Internal: everything map import checks on an attached map file before writing anything.

#include <string>
#include <string_view>

#include "visnav/store/database.h"
#include "visnav/store/map_exchange.h"

namespace visnav::store::detail {

struct CheckedMapFile {
  std::string mapName;
  MapFileCounts counts;
};

/// Checks the database attached as `alias` (see map_exchange.h for the list); StoreError
/// naming `file` and the first problem found.
CheckedMapFile checkMapFile(Database& db, std::string_view alias, const std::string& file);

}  // namespace visnav::store::detail
