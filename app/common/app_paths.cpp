#include "app_paths.h"

#include <unistd.h>

#include <array>
#include <cstdlib>

namespace visnav::app {

namespace fs = std::filesystem;

fs::path executableDir() {
  std::array<char, 4096> buf{};
  const ssize_t n = readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  if (n <= 0) return fs::current_path();
  return fs::path(std::string(buf.data(), static_cast<std::size_t>(n))).parent_path();
}

fs::path resourceDir() {
  if (const char* env = std::getenv("VISNAV_RESOURCE_DIR"); env && *env) return env;
  return fs::weakly_canonical(executableDir() / ".." / "share" / "visnav");
}

fs::path defaultWorldFile() { return resourceDir() / "worlds" / "default.json"; }
fs::path defaultDriveScript() { return resourceDir() / "scripts" / "default_drive.json"; }

}  // namespace visnav::app
