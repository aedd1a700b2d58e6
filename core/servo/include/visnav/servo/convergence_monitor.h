#pragma once
// Convergence from image errors alone (a real robot has no ground truth): every normalised
// error below its threshold for a number of consecutive iterations (10 by default).

#include <string>
#include <vector>

namespace visnav::servo {

class ConvergenceMonitor {
 public:
  ConvergenceMonitor(std::vector<double> thresholds, int consecutive = 10)
      : thresholds_(std::move(thresholds)), consecutive_(consecutive) {}

  /// Feed one iteration's errors (same order as the thresholds); an invalid iteration (no
  /// errors) resets the count. Returns converged().
  bool update(const std::vector<double>& errors, bool valid = true);
  bool converged() const { return count_ >= consecutive_; }
  int count() const { return count_; }
  void reset() { count_ = 0; }
  const std::vector<double>& thresholds() const { return thresholds_; }

 private:
  std::vector<double> thresholds_;
  int consecutive_;
  int count_ = 0;
};

}  // namespace visnav::servo
