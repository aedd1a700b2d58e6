#pragma once
// `visnav-cli bench hardware`: the rosbridge plugin against the in-process fake rosbridge robot
// (plugins/rosbridge/testing): command-to-odometry round trip, compressed-image decoding, and
// the safe-stop time from a dropped or silent connection to zero commands, and the replay rate of
// a recorded simulator run (docs/benchmarks.md).

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace visnav::bench {

struct HardwareBenchOptions {
  int injections = 50;  ///< alternately dropped and silent connections
  int roundtrips = 100;
  int decodes = 100;
  double replaySeconds = 5.0;  ///< simulated seconds recorded, then replayed for replay_fps
};

/// JSON: rosbridge_roundtrip_ms, image_decode_ms, safe_stop_ms (p99), their distributions,
/// replay_fps (a recorded corridor-centering run replayed in lock-step through perception and
/// the controller), machine, ...
nlohmann::json runHardwareBench(const HardwareBenchOptions& options);
/// safe_stop_ms <= 100 (issue 9), the replay reproduced its recording; returns the failed
/// checks and adds "checks" to out.
std::vector<std::string> checkHardwareBench(nlohmann::json& out);

}  // namespace visnav::bench
