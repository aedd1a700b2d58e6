#pragma once
// Time in VisNav: nanoseconds since the clock's epoch. The engine is paced by a Clock: the wall
// clock for real hardware, a simulated clock in lock-step for tests and the simulator.

#include <atomic>
#include <chrono>
#include <cstdint>

namespace visnav::hardware {

using Duration = std::chrono::nanoseconds;
/// A point in the clock's time, as the duration since its epoch.
using Time = std::chrono::nanoseconds;

inline double toSeconds(Duration d) { return std::chrono::duration<double>(d).count(); }
inline Duration fromSeconds(double s) {
  return std::chrono::duration_cast<Duration>(std::chrono::duration<double>(s));
}

class Clock {
 public:
  virtual ~Clock() = default;
  virtual Time now() const = 0;
  /// Block until now() >= t. A simulated clock jumps to t at once (lock-step).
  virtual void sleepUntil(Time t) = 0;
  /// True when time advances only through sleepUntil (deterministic lock-step).
  virtual bool isSimulated() const = 0;
};

/// Monotonic wall clock; epoch = construction.
class WallClock final : public Clock {
 public:
  WallClock();
  Time now() const override;
  void sleepUntil(Time t) override;
  bool isSimulated() const override { return false; }

 private:
  std::chrono::steady_clock::time_point epoch_;
};

/// Lock-step simulated clock: starts at zero and advances only when the engine sleeps.
class SimulatedClock final : public Clock {
 public:
  Time now() const override { return Time(now_.load()); }
  void sleepUntil(Time t) override;
  bool isSimulated() const override { return true; }

 private:
  std::atomic<std::int64_t> now_{0};
};

}  // namespace visnav::hardware
