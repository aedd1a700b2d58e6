#include "visnav/engine/cycle_statistics.h"

#include <algorithm>
#include <cmath>

namespace visnav::engine {

void CycleStatistics::add(double v) {
  if (samples_.size() < capacity_) {
    samples_.push_back(v);
  } else {
    samples_[next_] = v;
    next_ = (next_ + 1) % capacity_;
  }
  ++total_;
  sum_ += v;
  max_ = std::max(max_, v);
}

double CycleStatistics::percentile(double p) const {
  if (samples_.empty()) return 0.0;
  std::vector<double> s = samples_;
  const auto rank = static_cast<std::size_t>(
      std::clamp(std::ceil(p / 100.0 * static_cast<double>(s.size())) - 1.0, 0.0,
                 static_cast<double>(s.size() - 1)));
  std::nth_element(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(rank), s.end());
  return s[rank];
}

}  // namespace visnav::engine
