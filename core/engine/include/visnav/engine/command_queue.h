#pragma once

#include <deque>
#include <mutex>
#include <vector>

#include "visnav/engine/command.h"

namespace visnav::engine {

/// Thread-safe multi-producer queue; the engine drains it once per cycle.
class CommandQueue {
 public:
  void push(Command c) {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(c));
  }
  std::vector<Command> drain() {
    std::lock_guard lock(mutex_);
    std::vector<Command> out(std::make_move_iterator(queue_.begin()),
                             std::make_move_iterator(queue_.end()));
    queue_.clear();
    return out;
  }

 private:
  std::mutex mutex_;
  std::deque<Command> queue_;
};

}  // namespace visnav::engine
