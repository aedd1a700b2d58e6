#include "visnav/hardware/clock.h"

#include <thread>

namespace visnav::hardware {

WallClock::WallClock() : epoch_(std::chrono::steady_clock::now()) {}

Time WallClock::now() const {
  return std::chrono::duration_cast<Time>(std::chrono::steady_clock::now() - epoch_);
}

void WallClock::sleepUntil(Time t) {
  // Sleep to within ~1 ms of the target, then yield-spin: sleep_until alone overshoots by
  // the scheduler's slack, which eats the 5 ms period budget under load.
  constexpr auto kSpin = std::chrono::microseconds(1000);
  const auto target = epoch_ + t;
  if (target - std::chrono::steady_clock::now() > kSpin) std::this_thread::sleep_until(target - kSpin);
  while (std::chrono::steady_clock::now() < target) std::this_thread::yield();
}

void SimulatedClock::sleepUntil(Time t) {
  std::int64_t cur = now_.load();
  while (t.count() > cur && !now_.compare_exchange_weak(cur, t.count())) {
  }
}

}  // namespace visnav::hardware
