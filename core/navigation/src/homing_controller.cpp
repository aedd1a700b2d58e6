#include "visnav/navigation/homing_controller.h"

#include <algorithm>
#include <cmath>

namespace visnav::navigation {

std::string_view homingControllerName(HomingController c) {
  switch (c) {
    case HomingController::Jacobian:
      return "jacobian";
    case HomingController::Moments:
      return "moments";
    case HomingController::Polar:
      return "polar";
  }
  return "unknown";
}

}  // namespace visnav::navigation

namespace visnav::navigation {

geometry::Twist2D saturate(const geometry::Twist2D& t, const HomingLimits& limits) {
  if (!std::isfinite(t.v) || !std::isfinite(t.omega)) return {};
  double ratio = 1.0;  // eq. 4.15
  if (limits.vMax > 0) ratio = std::max(ratio, std::abs(t.v) / limits.vMax);
  if (limits.omegaMax > 0) ratio = std::max(ratio, std::abs(t.omega) / limits.omegaMax);
  return {t.v / ratio, t.omega / ratio};
}

}  // namespace visnav::navigation
