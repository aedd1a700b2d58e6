// libFuzzer target: the world file loader (core/sim/world_loader, docs/world-format.md).
// Any input must give a World or a WorldError; another exception, a crash or a sanitizer
// finding is a bug. The file name sits in resources/worlds so texture_dir resolves as for the
// shipped worlds.
#include <cstdint>
#include <string>

#include "scratch_file.h"
#include "visnav/sim/world_loader.h"
#include "visnav_build_paths.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The fixed-seed gate (dev.sh) runs in build-asan/ and must not see the checkout's path in
  // any string (error messages name the file): there the path is relative.
  static const std::filesystem::path file =
      std::filesystem::path(fuzz::inGate() ? ".." : visnav::build_paths::sourceDir()) /
      "resources/worlds/fuzz-input.json";
  try {
    const auto world =
        visnav::sim::parseWorld(std::string(reinterpret_cast<const char*>(data), size), file);
    (void)world;
  } catch (const visnav::sim::WorldError&) {
  }
  return 0;
}
