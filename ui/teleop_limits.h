#pragma once
// What full joystick deflection or a held key commands. The operator adjusts maxV and maxOmega
// in the teleop panel; the engine's safety stage clamps to the base's own limits anyway.

#include <numbers>

namespace visnav::ui {

struct TeleopLimits {
  static constexpr double kDegree = std::numbers::pi / 180.0;
  /// Upper bounds of the speed-limit spin boxes: the simulated base's hardware::BaseLimits.
  static constexpr double kMaxV = 0.5;                 ///< m/s
  static constexpr double kMaxOmega = 85.0 * kDegree;  ///< rad/s (about 1.5)

  double maxV = 0.3;                 ///< m/s
  double maxOmega = 45.0 * kDegree;  ///< rad/s
  double panRate = 45.0 * kDegree;   ///< rad/s while a pan key is held
  double tiltRate = 30.0 * kDegree;  ///< rad/s while a tilt key is held
};

}  // namespace visnav::ui
