#include "visnav/engine/rate_schedule.h"

namespace visnav::engine {

void RateSchedule::add(std::string name, hardware::Duration period,
                       std::function<void(hardware::Time)> task, hardware::Duration phase) {
  entries_.push_back({std::move(name), period, std::move(task), hardware::Time(phase)});
}

void RateSchedule::runDue(hardware::Time now) {
  for (auto& e : entries_) {
    if (now < e.next) continue;
    e.task(now);
    ++e.runs;
    if (e.period.count() <= 0) continue;
    // Keep the grid of due times; skip missed slots instead of running them in a burst.
    e.next += e.period;
    if (e.next <= now) e.next += e.period * ((now - e.next) / e.period + 1);
  }
}

std::uint64_t RateSchedule::runs(const std::string& name) const {
  for (const auto& e : entries_)
    if (e.name == name) return e.runs;
  return 0;
}

}  // namespace visnav::engine
