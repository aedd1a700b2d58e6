// libFuzzer target: drive scripts (core/engine/drive_script, docs/drive-script.md).
// Any input must give a DriveScript or a DriveScriptError.
#include <cstdint>
#include <string>

#include "visnav/engine/drive_script.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto script = visnav::engine::DriveScript::parse(
        std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
    if (script.segments.empty()) return 0;
    (void)script.at(script.duration() * 0.5);  // a parsed script must also be usable
  } catch (const visnav::engine::DriveScriptError&) {
  }
  return 0;
}
