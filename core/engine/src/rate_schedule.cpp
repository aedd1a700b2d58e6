#include "visnav/engine/rate_schedule.h"

#include <chrono>

namespace visnav::engine {

void RateSchedule::add(std::string name, hardware::Duration period,
                       std::function<void(hardware::Time)> task, hardware::Duration phase,
                       TaskKind kind) {
  entries_.push_back({std::move(name), period, std::move(task), hardware::Time(phase), kind, 0,
                      CycleStatistics(4096)});
}

DueRunTimes RateSchedule::runDue(hardware::Time now) {
  DueRunTimes out;
  for (auto& e : entries_) {
    if (now < e.next) continue;
    const auto t0 = std::chrono::steady_clock::now();
    e.task(now);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    e.ms.add(ms);
    (e.kind == TaskKind::LockStepWait ? out.waitMs : out.workMs) += ms;
    ++e.runs;
    if (e.period.count() <= 0) continue;
    // Keep the grid of due times; skip missed slots instead of running them in a burst.
    e.next += e.period;
    if (e.next <= now) e.next += e.period * ((now - e.next) / e.period + 1);
  }
  return out;
}

std::uint64_t RateSchedule::runs(const std::string& name) const {
  for (const auto& e : entries_)
    if (e.name == name) return e.runs;
  return 0;
}

std::vector<TaskTiming> RateSchedule::timings() const {
  std::vector<TaskTiming> out;
  out.reserve(entries_.size());
  for (const auto& e : entries_)
    out.push_back({e.name, e.runs, e.ms.percentile(50), e.ms.percentile(95), e.ms.max()});
  return out;
}

}  // namespace visnav::engine
