#pragma once
// Multi-rate schedule in clock time: work that need not run every cycle (localization at
// 2-5 Hz, homing at 10 Hz, ...) runs when its period has elapsed on the engine clock. In
// lock-step the clock is simulated, so the schedule is deterministic.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "visnav/engine/cycle_statistics.h"
#include "visnav/hardware/clock.h"

namespace visnav::engine {

/// Wall time one scheduled task took per run (what the cycle spends on it): which of the tasks
/// a cycle-time target is missed on.
struct TaskTiming {
  std::string name;
  std::uint64_t runs = 0;
  double medianMs = 0.0, p95Ms = 0.0, maxMs = 0.0;
};

/// What a task's run time is: the engine thread's work, or (lock-step only) waiting for a
/// background job so that the simulated clock does not run ahead of it. A lock-step wait is
/// what a robot's wall-clock engine never does (localization's collect polls there).
enum class TaskKind { Work, LockStepWait };

/// One cycle's scheduled tasks: the engine thread's work and its lock-step waits, ms.
struct DueRunTimes {
  double workMs = 0.0, waitMs = 0.0;
};

class RateSchedule {
 public:
  /// period 0 = every cycle. The first run is at the first cycle at or after `phase`.
  void add(std::string name, hardware::Duration period, std::function<void(hardware::Time)> task,
           hardware::Duration phase = hardware::Duration(0), TaskKind kind = TaskKind::Work);
  /// Run every task that is due at time now, in the order they were added.
  DueRunTimes runDue(hardware::Time now);
  /// How many times a task has run.
  std::uint64_t runs(const std::string& name) const;
  /// Each task's run times so far (percentiles over its newest 4096 runs), in schedule order.
  std::vector<TaskTiming> timings() const;

 private:
  struct Entry {
    std::string name;
    hardware::Duration period;
    std::function<void(hardware::Time)> task;
    hardware::Time next;
    TaskKind kind = TaskKind::Work;
    std::uint64_t runs = 0;
    CycleStatistics ms{4096};
  };
  std::vector<Entry> entries_;
};

}  // namespace visnav::engine
