#pragma once
// Where this build's sources, programs and plugins are, for the tests and fuzz targets.
// Functions, not macros: only <build>/build_paths/visnav_build_paths.cpp (CMakeLists.txt) holds
// the paths, so no other object's code or command line names the checkout, and a clone at
// another path (CI's) reuses ccache's objects of every test (docs/benchmarks.md, CI time).
#include <string>
#include <string_view>

namespace visnav::build_paths {

const char* sourceDir();      ///< the checkout
const char* cli();            ///< <build>/bin/visnav-cli
const char* pluginDir();      ///< the build's hardware and simulator plugins
const char* testPluginDir();  ///< the fault-injecting plugins of tests/plugins
/// sourceDir() followed by `relative` ("/resources/worlds/default.json").
std::string sourcePath(std::string_view relative);

}  // namespace visnav::build_paths
