#pragma once
// The clock a replay runs on, so the engine's times are the recording's times:
//  - LockStep: a simulated clock (time jumps on sleepUntil) started at the recording's start or
//    a seek time: deterministic, as fast as the controllers compute (tests, `replay` without
//    --speed);
//  - Paced: recorded time runs at `speed` x the wall clock (0.25x-8x).
// Both pause (sleepUntil waits), play, step (while paused: let one cycle through) and change
// speed from any thread. close() releases a waiting engine for good (before Engine::stop()).

#include <condition_variable>
#include <mutex>

#include "visnav/hardware/clock.h"

namespace visnav::recording {

class ReplayClock final : public hardware::Clock {
 public:
  enum class Mode { LockStep, Paced };
  static constexpr double kMinSpeed = 0.25, kMaxSpeed = 8.0;

  /// Throws std::invalid_argument for a speed outside 0.25-8.
  ReplayClock(Mode mode, hardware::Time start, double speed = 1.0);

  hardware::Time now() const override;
  void sleepUntil(hardware::Time t) override;
  bool isSimulated() const override { return mode_ == Mode::LockStep; }

  void pause();
  void play();
  /// While paused: the next sleepUntil returns at once, the clock at its time (one cycle).
  void step();
  void setSpeed(double speed);
  double speed() const;
  bool paused() const;
  /// Release every sleepUntil from now on (the engine is being stopped).
  void close();

 private:
  hardware::Time nowLocked() const;
  void rebase();

  Mode mode_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  hardware::Time base_;  ///< clock time at wallBase_ (paced) or the current time (lock-step)
  std::chrono::steady_clock::time_point wallBase_;
  double speed_;
  bool paused_ = false, closed_ = false;
  int steps_ = 0;
};

}  // namespace visnav::recording
