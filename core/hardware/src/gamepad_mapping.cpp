#include "visnav/hardware/gamepad_mapping.h"

#include <algorithm>
#include <cmath>

namespace visnav::hardware {

std::string GamepadMapping::validate() const {
  if (!(deadZone >= 0.0 && deadZone < 1.0)) return "deadZone: must be in [0, 1)";
  if (!(slowScale > 0.0 && slowScale <= 1.0)) return "slowScale: must be in (0, 1]";
  if (!(maxPanRate >= 0.0) || !(maxTiltRate >= 0.0) || !std::isfinite(maxPanRate) ||
      !std::isfinite(maxTiltRate))
    return "maxPanRate/maxTiltRate: must be finite and >= 0";
  if (deadMan == emergencyStop) return "deadMan: must differ from emergencyStop";
  return {};
}

double applyDeadZone(double value, double deadZone) {
  if (!std::isfinite(value)) return 0.0;
  const double v = std::clamp(value, -1.0, 1.0);
  const double m = std::abs(v);
  if (m <= deadZone) return 0.0;
  return std::copysign((m - deadZone) / (1.0 - deadZone), v);
}

GamepadCommand mapGamepad(const GamepadState& s, const GamepadMapping& m, double maxV,
                          double maxOmega) {
  GamepadCommand c;
  c.connected = s.connected;
  if (!s.connected) return c;
  c.emergencyStop = s.pressed(m.emergencyStop);
  c.deadMan = s.pressed(m.deadMan) && !c.emergencyStop;
  if (!c.deadMan) return c;
  const double scale = s.pressed(m.fullSpeed) ? 1.0 : m.slowScale;
  c.twist.v = -applyDeadZone(s.axis(GamepadAxis::LeftY), m.deadZone) * maxV * scale;
  c.twist.omega = -applyDeadZone(s.axis(GamepadAxis::LeftX), m.deadZone) * maxOmega * scale;
  if (m.panTiltOnRightStick) {
    c.panRate = -applyDeadZone(s.axis(GamepadAxis::RightX), m.deadZone) * m.maxPanRate;
    c.tiltRate = -applyDeadZone(s.axis(GamepadAxis::RightY), m.deadZone) * m.maxTiltRate;
  }
  return c;
}

}  // namespace visnav::hardware
