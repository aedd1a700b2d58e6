#pragma once
// Where the executables find their files. The build tree mirrors the install tree, so the
// same rules work for both: <exe dir>/../share/visnav for resources, overridable by
// VISNAV_RESOURCE_DIR.

#include <filesystem>

namespace visnav::app {

std::filesystem::path resourceDir();
std::filesystem::path defaultWorldFile();
std::filesystem::path defaultDriveScript();

}  // namespace visnav::app
