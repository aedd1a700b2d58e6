#pragma once
// Waiting on the wall clock in fault-injection tests and `visnav-cli bench faults`: poll a
// condition until it holds, whether the fault base is being driven, and the engine's cycle rate.

#include <chrono>
#include <functional>
#include <thread>

#include "visnav/engine/engine.h"
#include "visnav/faults/fault_devices.h"

namespace visnav::faults {

/// Polls `cond` every `poll` until it holds or `timeout` has passed; checks once more at the end.
inline bool waitFor(const std::function<bool()>& cond,
                    std::chrono::milliseconds timeout = std::chrono::milliseconds(3000),
                    std::chrono::milliseconds poll = std::chrono::milliseconds(2)) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    if (cond()) return true;
    std::this_thread::sleep_for(poll);
  }
  return cond();
}

/// The base's last command drives forward (faster than 0.1 m/s).
inline bool moving(FaultBase& base) {
  const auto e = base.last();
  return e && e->cmd.v > 0.1;
}

/// The engine's cycles per second over `window` of the wall clock (its telemetry's counter).
inline double cyclesPerSecond(engine::Engine& eng, std::chrono::milliseconds window) {
  const auto c0 = eng.telemetry()->cycle;
  const auto t0 = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(window);
  const auto c1 = eng.telemetry()->cycle;
  return static_cast<double>(c1 - c0) /
         std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace visnav::faults
