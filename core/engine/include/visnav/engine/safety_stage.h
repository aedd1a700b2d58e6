#pragma once
// The one stage every actuator command passes before it reaches hardware: non-finite values and
// values beyond outOfRangeFactor x the limit are refused (the caller safe-stops), the others are
// saturated to the device limits.

#include <optional>
#include <string>

#include "visnav/geometry/robot_pose.h"
#include "visnav/hardware/devices.h"

namespace visnav::engine {

struct SafetyVerdict {
  geometry::Twist2D twist;           ///< saturated, always finite
  std::optional<std::string> fault;  ///< set when the input was not finite or out of range
};

/// outOfRangeFactor <= 0: every finite value is saturated.
SafetyVerdict limitTwist(const geometry::Twist2D& cmd, const hardware::BaseLimits& limits,
                         double outOfRangeFactor = 0.0);

struct PanTiltVerdict {
  double pan = 0.0, tilt = 0.0;
  std::optional<std::string> fault;
};

/// Acceleration limit of the safety stage: each component moves from `previous` towards
/// `target` by at most max * dt; a change towards zero (slowing down, stopping) is never
/// limited. max <= 0 leaves that component unlimited. Inputs must be finite (limitTwist first).
geometry::Twist2D limitAcceleration(const geometry::Twist2D& target,
                                    const geometry::Twist2D& previous, double maxLinear,
                                    double maxAngular, double dt);
/// The same rule for one rate (pan-tilt joints).
double limitRateChange(double target, double previous, double maxAccel, double dt);

PanTiltVerdict limitPanTiltRates(double pan, double tilt, const hardware::PanTiltLimits& limits,
                                 double outOfRangeFactor = 0.0);

}  // namespace visnav::engine
