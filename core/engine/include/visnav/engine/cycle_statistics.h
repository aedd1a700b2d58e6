#pragma once

#include <cstddef>
#include <vector>

namespace visnav::engine {

/// Samples of a quantity (ms) with mean and percentiles; keeps at most `capacity` samples
/// (the newest ones) so a long run does not grow without bound.
class CycleStatistics {
 public:
  explicit CycleStatistics(std::size_t capacity = 1 << 20) : capacity_(capacity) {}
  void add(double v);
  std::size_t count() const { return total_; }
  double mean() const { return total_ ? sum_ / static_cast<double>(total_) : 0.0; }
  /// p in [0, 100] over the kept samples (nearest rank).
  double percentile(double p) const;
  double max() const { return max_; }

 private:
  std::size_t capacity_;
  std::vector<double> samples_;
  std::size_t next_ = 0, total_ = 0;
  double sum_ = 0.0, max_ = 0.0;
};

}  // namespace visnav::engine
