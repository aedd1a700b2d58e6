#pragma once
// Gamepad teleoperation of the robot: each pad state (GamepadInput) is mapped by
// hardware::mapGamepad; while the dead-man button is held the twist and pan-tilt rates are held
// in the EngineBridge (source Gamepad), otherwise released (the robot stops at once); the
// e-stop button latches the emergency stop; unplugging the pad releases everything. After an
// emergency or safe stop (EngineBridge::heldInputDropped) the dead-man must be let go and
// pressed again: a held button does not restart the robot after a resume.

#include <QObject>

#include "engine_bridge.h"
#include "teleop_limits.h"
#include "visnav/hardware/gamepad_mapping.h"

namespace visnav::ui {

class GamepadTeleop : public QObject {
  Q_OBJECT
 public:
  GamepadTeleop(EngineBridge& bridge, QObject* parent = nullptr);

  void setLimits(const TeleopLimits& limits) { limits_ = limits; }
  void setMapping(const hardware::GamepadMapping& mapping) { mapping_ = mapping; }
  const hardware::GamepadMapping& mapping() const { return mapping_; }
  const hardware::GamepadCommand& lastCommand() const { return last_; }

 public slots:
  void apply(const visnav::hardware::GamepadState& state);
  /// Held input was dropped (a stop): the dead-man must be released before it drives again.
  void dropHeld();

 signals:
  /// What the pad commands now, for the teleop panel's readout.
  void commandChanged(const visnav::hardware::GamepadCommand& command, const QString& padName);

 private:
  EngineBridge& bridge_;
  TeleopLimits limits_;
  hardware::GamepadMapping mapping_;
  hardware::GamepadCommand last_;
  bool estopWasPressed_ = false;
  bool needsRelease_ = false;
};

}  // namespace visnav::ui
