// libFuzzer target: hardware profiles (core/hardware/hardware_profile, docs/hardware.md), read
// from a file as `visnav --profile` and `visnav-cli hardware` do. Any input must give a
// HardwareProfile or a ProfileError; a profile that loads must also write back (toJson) to
// text that parses to the same entries.
#include <cstdint>
#include <cstdlib>

#include "scratch_file.h"
#include "visnav/hardware/hardware_profile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::ScratchFile file(".json");
  using namespace visnav::hardware;
  HardwareProfile profile;
  try {
    profile = loadHardwareProfile(file.write(data, size));
  } catch (const ProfileError&) {
    return 0;
  }
  const auto again = parseHardwareProfile(toJson(profile), "round-trip");
  if (again.name != profile.name || again.description != profile.description ||
      again.devices.size() != profile.devices.size())
    std::abort();
  for (std::size_t i = 0; i < again.devices.size(); ++i)
    if (again.devices[i].plugin != profile.devices[i].plugin ||
        again.devices[i].provides != profile.devices[i].provides)
      std::abort();
  return 0;
}
