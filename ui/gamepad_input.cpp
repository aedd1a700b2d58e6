#include "gamepad_input.h"

#include <SDL2/SDL.h>

#include <algorithm>

namespace visnav::ui {
namespace {

SDL_GameController* pad(void* p) {
  return static_cast<SDL_GameController*>(p);
}

}  // namespace

GamepadInput::GamepadInput(QObject* parent) : QObject(parent) {
  SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");  // the window need not be SDL's
  if (SDL_InitSubSystem(SDL_INIT_GAMECONTROLLER) != 0) {
    error_ = tr("Gamepad support unavailable: %1").arg(QString::fromUtf8(SDL_GetError()));
    return;
  }
  available_ = true;
  timer_.setInterval(kPollPeriodMs);
  connect(&timer_, &QTimer::timeout, this, &GamepadInput::poll);
  timer_.start();
}

GamepadInput::~GamepadInput() {
  if (!available_) return;
  close();
  SDL_QuitSubSystem(SDL_INIT_GAMECONTROLLER);
}

void GamepadInput::openFirst() {
  for (int i = 0; i < SDL_NumJoysticks() && !controller_; ++i) {
    if (!SDL_IsGameController(i)) continue;
    if (auto* c = SDL_GameControllerOpen(i)) {
      controller_ = c;
      instance_ = SDL_JoystickInstanceID(SDL_GameControllerGetJoystick(c));
      const char* name = SDL_GameControllerName(c);
      state_ = {};
      state_.connected = true;
      state_.name = name ? name : "game controller";
      emit connectionChanged(QString::fromStdString(state_.name));
    }
  }
}

void GamepadInput::close() {
  if (!controller_) return;
  SDL_GameControllerClose(pad(controller_));
  controller_ = nullptr;
  instance_ = -1;
  state_ = {};
  emit connectionChanged({});
}

void GamepadInput::poll() {
  if (!available_) return;
  SDL_Event e;
  bool removed = false;
  while (SDL_PollEvent(&e)) {
    if (e.type == SDL_CONTROLLERDEVICEREMOVED && e.cdevice.which == instance_) removed = true;
  }
  if (removed || (controller_ && !SDL_GameControllerGetAttached(pad(controller_)))) close();
  if (!controller_) openFirst();
  if (controller_) {
    SDL_GameControllerUpdate();
    auto* c = pad(controller_);
    for (int a = 0; a < static_cast<int>(hardware::GamepadAxis::Count); ++a) {
      const double raw = SDL_GameControllerGetAxis(c, static_cast<SDL_GameControllerAxis>(a));
      state_.axes[static_cast<std::size_t>(a)] = std::clamp(raw / 32767.0, -1.0, 1.0);
    }
    std::uint32_t buttons = 0;
    for (int b = 0; b < static_cast<int>(hardware::GamepadButton::Count); ++b)
      if (SDL_GameControllerGetButton(c, static_cast<SDL_GameControllerButton>(b)))
        buttons |= 1u << static_cast<unsigned>(b);
    state_.buttons = buttons;
  }
  emit stateChanged(state_);
}

}  // namespace visnav::ui
