#include "visnav/servo/camera_twist.h"

#include <algorithm>

namespace visnav::servo {

CameraTwist saturate(const CameraTwist& t, const VelocityLimits& limits) {
  if (!t.v.allFinite() || !t.w.allFinite()) return {};
  double ratio = 1.0;
  for (int i = 0; i < 3; ++i) {
    if (limits.linear > 0) ratio = std::max(ratio, std::abs(t.v(i)) / limits.linear);
    if (limits.angular > 0) ratio = std::max(ratio, std::abs(t.w(i)) / limits.angular);
  }
  return {t.v / ratio, t.w / ratio};
}

}  // namespace visnav::servo
