#include "app_paths.h"

#include "visnav/hardware/process_paths.h"

#include <cstdlib>

namespace visnav::app {

namespace fs = std::filesystem;

fs::path resourceDir() {
  if (const char* env = std::getenv("VISNAV_RESOURCE_DIR"); env && *env) return env;
  return fs::weakly_canonical(hardware::executableDir() / ".." / "share" / "visnav");
}

fs::path defaultWorldFile() { return resourceDir() / "worlds" / "default.json"; }
fs::path defaultDriveScript() { return resourceDir() / "scripts" / "default_drive.json"; }

}  // namespace visnav::app
