#include "visnav/store/default_path.h"

#include <cstdlib>

#include "visnav/store/store_error.h"

namespace visnav::store {

std::filesystem::path defaultDatabasePath() {
  // Same rule as QStandardPaths::AppDataLocation on Linux: GenericDataLocation (XDG_DATA_HOME,
  // else ~/.local/share) / organizationName / applicationName.
  std::filesystem::path dataHome;
  if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && *xdg) {
    const std::filesystem::path candidate(xdg);
    if (candidate.is_absolute()) dataHome = candidate;
  }
  if (dataHome.empty()) {
    const char* home = std::getenv("HOME");
    if (!home || !*home) {
      throw StoreError(
          "VisNav database: cannot find the default location because HOME is not set; set HOME "
          "or XDG_DATA_HOME, or give the database file explicitly");
    }
    dataHome = std::filesystem::path(home) / ".local" / "share";
  }
  return dataHome / "VisNav" / "visnav" / "visnav.db";
}

}  // namespace visnav::store
