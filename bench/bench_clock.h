#pragma once
// Wall-clock timing of bench stages: one definition for every suite.

#include <chrono>

namespace visnav::bench {

/// Milliseconds of steady-clock time since `t0`.
inline double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace visnav::bench
