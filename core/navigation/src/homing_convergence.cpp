#include "visnav/navigation/homing_convergence.h"

#include <cmath>

namespace visnav::navigation {

bool HomingConvergence::update(const PlanarHomingErrors& e) {
  const bool inside = e.valid && std::abs(e.lateral) <= t_.lateral &&
                      std::abs(e.longitudinal) <= t_.longitudinal &&
                      std::abs(e.heading) <= t_.heading;
  count_ = inside ? count_ + 1 : 0;
  return count_ >= t_.consecutive;
}

}  // namespace visnav::navigation
