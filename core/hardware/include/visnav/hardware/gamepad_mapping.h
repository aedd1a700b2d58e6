#pragma once
// Gamepad teleoperation as plain data (docs/hardware.md, "Gamepad"): the state of a standard
// game controller (SDL's layout: two sticks, two triggers, face and shoulder buttons) and the
// mapping to a base twist and pan-tilt rates with a dead zone, speed scaling, a dead-man button
// and an e-stop button. The UI reads the pad through SDL2 (ui/gamepad_input.h) and feeds this.

#include <array>
#include <cstdint>
#include <string>

#include "visnav/geometry/robot_pose.h"

namespace visnav::hardware {

/// Axes in SDL game-controller order. Sticks in [-1, 1] (+x right, +y down); triggers [0, 1].
enum class GamepadAxis { LeftX, LeftY, RightX, RightY, TriggerLeft, TriggerRight, Count };
/// Buttons in SDL game-controller order.
enum class GamepadButton {
  A,
  B,
  X,
  Y,
  Back,
  Guide,
  Start,
  LeftStick,
  RightStick,
  LeftShoulder,
  RightShoulder,
  DpadUp,
  DpadDown,
  DpadLeft,
  DpadRight,
  Count
};

struct GamepadState {
  bool connected = false;
  std::string name;  ///< the controller's name, as the driver reports it
  std::array<double, static_cast<std::size_t>(GamepadAxis::Count)> axes{};
  std::uint32_t buttons = 0;  ///< bit i = GamepadButton i pressed

  double axis(GamepadAxis a) const { return axes[static_cast<std::size_t>(a)]; }
  bool pressed(GamepadButton b) const { return (buttons >> static_cast<unsigned>(b)) & 1u; }
};

struct GamepadMapping {
  double deadZone = 0.15;  ///< |stick| below this reads as zero; above, rescaled to [0, 1]
  GamepadButton deadMan = GamepadButton::LeftShoulder;     ///< held, or nothing moves
  GamepadButton emergencyStop = GamepadButton::B;          ///< latches the e-stop
  GamepadButton fullSpeed = GamepadButton::RightShoulder;  ///< held: the full speed limits
  double slowScale = 0.5;  ///< share of the limits without fullSpeed held
  bool panTiltOnRightStick = true;
  double maxPanRate = 1.0, maxTiltRate = 0.8;  ///< rad/s at full right-stick deflection

  /// Empty when usable, else what is wrong, naming the field.
  std::string validate() const;
};

struct GamepadCommand {
  bool connected = false;
  bool emergencyStop = false;            ///< the e-stop button is pressed
  bool deadMan = false;                  ///< the dead-man button is held (and the pad connected)
  geometry::Twist2D twist;               ///< zero unless deadMan
  double panRate = 0.0, tiltRate = 0.0;  ///< rad/s, zero unless deadMan
};

/// Dead zone with rescaling: 0 inside, then linear from 0 at the edge to +-1 at full travel.
double applyDeadZone(double value, double deadZone);

/// The teleop command of a pad state. Stick up drives forward, stick left turns left
/// (positive omega, docs/frames.md); right stick left pans left, up tilts up.
GamepadCommand mapGamepad(const GamepadState& state, const GamepadMapping& mapping, double maxV,
                          double maxOmega);

}  // namespace visnav::hardware
