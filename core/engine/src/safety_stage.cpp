#include "visnav/engine/safety_stage.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace visnav::engine {

namespace {

/// The fault text when |value| is beyond factor x limit (factor > 0, limit > 0), else empty.
std::string outOfRange(const char* what, double value, double limit, double factor,
                       const char* unit) {
  if (!(factor > 0.0 && limit > 0.0) || std::abs(value) <= factor * limit) return {};
  std::ostringstream s;
  s << "out-of-range " << what << " command (" << value << " " << unit << ", more than " << factor
    << " x the limit " << limit << ")";
  return s.str();
}

}  // namespace

SafetyVerdict limitTwist(const geometry::Twist2D& cmd, const hardware::BaseLimits& limits,
                         double outOfRangeFactor) {
  SafetyVerdict out;
  if (!std::isfinite(cmd.v) || !std::isfinite(cmd.omega)) {
    out.fault = "non-finite twist command (v " + std::to_string(cmd.v) + ", omega " +
                std::to_string(cmd.omega) + ")";
    return out;  // zero twist
  }
  for (const auto& f :
       {outOfRange("linear velocity", cmd.v, limits.maxV, outOfRangeFactor, "m/s"),
        outOfRange("angular velocity", cmd.omega, limits.maxOmega, outOfRangeFactor, "rad/s")})
    if (!f.empty()) {
      out.fault = f;
      return out;  // zero twist
    }
  out.twist.v = std::clamp(cmd.v, -limits.maxV, limits.maxV);
  out.twist.omega = std::clamp(cmd.omega, -limits.maxOmega, limits.maxOmega);
  return out;
}

double limitRateChange(double target, double previous, double maxAccel, double dt) {
  if (maxAccel <= 0) return target;
  // Slowing down: target between 0 and previous (same sign or zero).
  if (target == 0.0 || (target * previous > 0 && std::abs(target) <= std::abs(previous)))
    return target;
  const double step = maxAccel * std::max(dt, 0.0);
  return previous + std::clamp(target - previous, -step, step);
}

geometry::Twist2D limitAcceleration(const geometry::Twist2D& target,
                                    const geometry::Twist2D& previous, double maxLinear,
                                    double maxAngular, double dt) {
  return {limitRateChange(target.v, previous.v, maxLinear, dt),
          limitRateChange(target.omega, previous.omega, maxAngular, dt)};
}

PanTiltVerdict limitPanTiltRates(double pan, double tilt, const hardware::PanTiltLimits& limits,
                                 double outOfRangeFactor) {
  PanTiltVerdict out;
  if (!std::isfinite(pan) || !std::isfinite(tilt)) {
    out.fault = "non-finite pan-tilt rate command";
    return out;
  }
  for (const auto& f :
       {outOfRange("pan rate", pan, limits.maxPanRate, outOfRangeFactor, "rad/s"),
        outOfRange("tilt rate", tilt, limits.maxTiltRate, outOfRangeFactor, "rad/s")})
    if (!f.empty()) {
      out.fault = f;
      return out;
    }
  out.pan = std::clamp(pan, -limits.maxPanRate, limits.maxPanRate);
  out.tilt = std::clamp(tilt, -limits.maxTiltRate, limits.maxTiltRate);
  return out;
}

}  // namespace visnav::engine
