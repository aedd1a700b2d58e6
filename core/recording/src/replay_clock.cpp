#include "visnav/recording/replay_clock.h"

#include <stdexcept>
#include <string>

namespace visnav::recording {

using hardware::Time;
using Steady = std::chrono::steady_clock;

namespace {
double checkedSpeed(double s) {
  if (!(s >= ReplayClock::kMinSpeed && s <= ReplayClock::kMaxSpeed))
    throw std::invalid_argument("replay speed " + std::to_string(s) + ": must be 0.25-8");
  return s;
}
}  // namespace

ReplayClock::ReplayClock(Mode mode, Time start, double speed)
    : mode_(mode), base_(start), wallBase_(Steady::now()), speed_(checkedSpeed(speed)) {}

Time ReplayClock::nowLocked() const {
  if (mode_ == Mode::LockStep || paused_) return base_;
  const auto wall = std::chrono::duration<double, std::nano>(Steady::now() - wallBase_).count();
  return base_ + Time(static_cast<std::int64_t>(wall * speed_));
}

Time ReplayClock::now() const {
  std::lock_guard lock(mutex_);
  return nowLocked();
}

void ReplayClock::rebase() {
  base_ = nowLocked();
  wallBase_ = Steady::now();
}

void ReplayClock::sleepUntil(Time t) {
  std::unique_lock lock(mutex_);
  for (;;) {
    if (closed_) return;
    if (paused_) {
      if (steps_ > 0) {
        --steps_;
        if (t > base_) base_ = t;
        return;
      }
      changed_.wait(lock);
      continue;
    }
    const Time now = nowLocked();
    if (now >= t) return;
    if (mode_ == Mode::LockStep) {
      base_ = t;
      return;
    }
    // Wait the wall time left at this speed, waking for pause / speed changes.
    const auto wall = std::chrono::duration<double, std::nano>((t - now).count() / speed_);
    changed_.wait_for(lock, std::chrono::duration_cast<std::chrono::nanoseconds>(wall));
  }
}

void ReplayClock::pause() {
  std::lock_guard lock(mutex_);
  if (paused_) return;
  rebase();
  paused_ = true;
  changed_.notify_all();
}

void ReplayClock::play() {
  std::lock_guard lock(mutex_);
  if (!paused_) return;
  paused_ = false;
  wallBase_ = Steady::now();
  steps_ = 0;
  changed_.notify_all();
}

void ReplayClock::step() {
  std::lock_guard lock(mutex_);
  if (!paused_) return;
  ++steps_;
  changed_.notify_all();
}

void ReplayClock::setSpeed(double speed) {
  const double s = checkedSpeed(speed);
  std::lock_guard lock(mutex_);
  rebase();
  speed_ = s;
  changed_.notify_all();
}

double ReplayClock::speed() const {
  std::lock_guard lock(mutex_);
  return speed_;
}

bool ReplayClock::paused() const {
  std::lock_guard lock(mutex_);
  return paused_;
}

void ReplayClock::close() {
  std::lock_guard lock(mutex_);
  closed_ = true;
  changed_.notify_all();
}

}  // namespace visnav::recording
