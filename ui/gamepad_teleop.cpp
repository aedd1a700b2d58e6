#include "gamepad_teleop.h"

#include <cmath>

namespace visnav::ui {

GamepadTeleop::GamepadTeleop(EngineBridge& bridge, QObject* parent)
    : QObject(parent), bridge_(bridge) {}

void GamepadTeleop::dropHeld() {
  needsRelease_ = true;  // until the dead-man button is seen released
  last_.deadMan = false;
}

void GamepadTeleop::apply(const hardware::GamepadState& state) {
  auto c = hardware::mapGamepad(state, mapping_, limits_.maxV, limits_.maxOmega);
  if (!state.connected || !state.pressed(mapping_.deadMan)) needsRelease_ = false;  // let go
  if (needsRelease_) {  // still held since the stop: fresh input is needed
    c.deadMan = false;
    c.twist = {};
    c.panRate = c.tiltRate = 0.0;
  }
  // The e-stop acts on the press, not while held (a held button must not re-latch a resume).
  if (c.emergencyStop && !estopWasPressed_) bridge_.emergencyStop();
  estopWasPressed_ = c.emergencyStop;
  if (c.deadMan) {
    bridge_.holdTwist(TwistSource::Gamepad, c.twist);
    if (c.panRate != 0.0 || c.tiltRate != 0.0)
      bridge_.holdPanTiltRates(PanTiltSource::Gamepad, c.panRate, c.tiltRate);
    else
      bridge_.releasePanTilt(PanTiltSource::Gamepad);
  } else if (last_.deadMan || !c.connected) {
    bridge_.releaseTwist(TwistSource::Gamepad);
    bridge_.releasePanTilt(PanTiltSource::Gamepad);
  }
  const bool changed = c.deadMan != last_.deadMan || c.connected != last_.connected ||
                       c.emergencyStop != last_.emergencyStop ||
                       std::abs(c.twist.v - last_.twist.v) > 1e-3 ||
                       std::abs(c.twist.omega - last_.twist.omega) > 1e-3;
  last_ = c;
  if (changed) emit commandChanged(c, QString::fromStdString(state.name));
}

}  // namespace visnav::ui
