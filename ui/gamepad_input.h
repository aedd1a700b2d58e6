#pragma once
// A game controller read through SDL2 (Qt 6 has no gamepad module): polled at 50 Hz on the UI
// thread; hot-plug (the first controller found is used; when it is unplugged the next one, if
// any, takes over); every poll emits the state. The object owns SDL's game-controller
// subsystem for its lifetime (SDL_InitSubSystem / SDL_QuitSubSystem are reference counted).
// Without a usable SDL joystick backend, available() is false and error() says why.

#include <QObject>
#include <QTimer>

#include "visnav/hardware/gamepad_mapping.h"

namespace visnav::ui {

class GamepadInput : public QObject {
  Q_OBJECT
 public:
  static constexpr int kPollPeriodMs = 20;

  explicit GamepadInput(QObject* parent = nullptr);
  ~GamepadInput() override;

  bool available() const { return available_; }
  QString error() const { return error_; }
  const hardware::GamepadState& state() const { return state_; }

  /// Read the pad now (the timer does this every kPollPeriodMs).
  void poll();

 signals:
  void stateChanged(const visnav::hardware::GamepadState& state);
  /// The pad was plugged in (name) or unplugged (empty name).
  void connectionChanged(const QString& name);

 private:
  void openFirst();
  void close();

  bool available_ = false;
  QString error_;
  QTimer timer_;
  void* controller_ = nullptr;  ///< SDL_GameController*, kept out of this header
  int instance_ = -1;           ///< its SDL joystick instance id
  hardware::GamepadState state_;
};

}  // namespace visnav::ui
