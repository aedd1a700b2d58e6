#pragma once
// Commands that enter the engine through its queue (read at the start of every cycle).

#include <string>
#include <variant>

#include "visnav/geometry/robot_pose.h"

namespace visnav::engine {

/// Teleoperation twist; dead-man: it lapses when no teleop command arrives for
/// EngineConfig::deadManTimeout.
struct TeleopTwist {
  geometry::Twist2D twist;
};

/// Pan-tilt joint rates in rad/s; dead-man like TeleopTwist.
struct PanTiltRates {
  double pan = 0.0;
  double tilt = 0.0;
};

/// Command of an autonomous controller (a mission's behaviour arbiter, a homing or servo task):
/// base twist and optionally pan-tilt rates, with the same dead-man as teleoperation (it lapses
/// after EngineConfig::deadManTimeout without a new one). The operator's teleoperation, while
/// within its dead-man, takes precedence over it. Passes the same safety stage.
struct AutonomousMotion {
  geometry::Twist2D twist;
  bool drivesPanTilt = false;  ///< pan/tilt below are commanded (else the pan-tilt is left alone)
  double pan = 0.0, tilt = 0.0;
  std::string source;  ///< who commands, for telemetry ("mission: obstacle avoidance")
};

/// Explicit operator action that clears a latched emergency stop or safe stop. Device faults
/// are cleared too, except for a device still blocked inside a call: then the stop stays
/// latched with "cannot resume: ...".
struct Resume {};

/// Latch a safe stop (every actuator commanded to zero) with `reason` in telemetry, as a device
/// fault does; for faults a scheduled task finds in sensor data (e.g. a camera image of the
/// wrong size). Applied in the cycle it is posted in; only Resume clears it.
struct SafeStop {
  std::string reason;
};

/// Ends the engine loop after the current cycle; actuators are commanded to zero first.
struct Shutdown {};

using Command =
    std::variant<TeleopTwist, PanTiltRates, AutonomousMotion, Resume, SafeStop, Shutdown>;

}  // namespace visnav::engine
