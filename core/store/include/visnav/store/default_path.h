#pragma once

#include <filesystem>

namespace visnav::store {

/// Where VisNav keeps its database unless told otherwise:
///   $XDG_DATA_HOME/VisNav/visnav/visnav.db   if XDG_DATA_HOME is set and absolute,
///   $HOME/.local/share/VisNav/visnav/visnav.db otherwise.
/// This is QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/visnav.db" for
/// organizationName "VisNav" and applicationName "visnav" on Linux (core has no Qt, so it is
/// computed here; tests/store checks the two agree). A relative XDG_DATA_HOME is ignored, as the
/// XDG base directory specification asks. Does not create anything; Database::open creates the
/// missing directories. Throws StoreError when HOME is unset or empty and XDG_DATA_HOME does not
/// apply.
std::filesystem::path defaultDatabasePath();

}  // namespace visnav::store
