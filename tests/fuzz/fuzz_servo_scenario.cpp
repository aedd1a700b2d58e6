// libFuzzer target: servo scenario files of `visnav-cli servo` (bench/servo_bench_scenario,
// docs/servo-scenarios.md). Any input must give a scenario or a std::runtime_error naming the
// file; a JSON library exception escaping, a crash or a sanitizer finding is a bug. A loaded
// scenario must also build its controller.
#include <cstdint>
#include <stdexcept>

#include "scratch_file.h"
#include "servo_bench_scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::ScratchFile file(".json");
  try {
    const auto scenario = visnav::bench::loadServoScenario(file.write(data, size));
    (void)visnav::bench::makeServoController(scenario);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
