#pragma once
// Multi-rate schedule in clock time: work that need not run every cycle (localization at
// 2-5 Hz, homing at 10 Hz, ...) runs when its period has elapsed on the engine clock. In
// lock-step the clock is simulated, so the schedule is deterministic.

#include <functional>
#include <string>
#include <vector>

#include "visnav/hardware/clock.h"

namespace visnav::engine {

class RateSchedule {
 public:
  /// period 0 = every cycle. The first run is at the first cycle at or after `phase`.
  void add(std::string name, hardware::Duration period, std::function<void(hardware::Time)> task,
           hardware::Duration phase = hardware::Duration(0));
  /// Run every task that is due at time now, in the order they were added.
  void runDue(hardware::Time now);
  /// How many times a task has run.
  std::uint64_t runs(const std::string& name) const;

 private:
  struct Entry {
    std::string name;
    hardware::Duration period;
    std::function<void(hardware::Time)> task;
    hardware::Time next;
    std::uint64_t runs = 0;
  };
  std::vector<Entry> entries_;
};

}  // namespace visnav::engine
