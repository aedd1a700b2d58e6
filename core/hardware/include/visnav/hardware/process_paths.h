#pragma once

#include <filesystem>

namespace visnav::hardware {

/// The directory of the running executable (/proc/self/exe); the current directory if unknown.
/// The build tree mirrors the install tree, so plugins and resources are found relative to it.
std::filesystem::path executableDir();

}  // namespace visnav::hardware
