#include "keyboard_teleop.h"

#include <array>

namespace visnav::ui {

namespace {

constexpr std::array kBaseKeys{Qt::Key_Up, Qt::Key_Down, Qt::Key_Left, Qt::Key_Right,
                               Qt::Key_W,  Qt::Key_S,    Qt::Key_A,    Qt::Key_D};
constexpr std::array kPanTiltKeys{Qt::Key_I, Qt::Key_K, Qt::Key_J, Qt::Key_L};

template <typename Keys>
bool contains(const Keys& keys, int key) {
  for (auto k : keys)
    if (k == key) return true;
  return false;
}

}  // namespace

bool KeyboardTeleop::isDrivingKey(int key) {
  return contains(kBaseKeys, key) || contains(kPanTiltKeys, key);
}

bool KeyboardTeleop::drivingBase() const {
  for (auto k : kBaseKeys)
    if (keys_.count(k)) return true;
  return false;
}

bool KeyboardTeleop::movingPanTilt() const {
  for (auto k : kPanTiltKeys)
    if (keys_.count(k)) return true;
  return false;
}

geometry::Twist2D KeyboardTeleop::twist() const {
  const int forward = int(held(Qt::Key_Up, Qt::Key_W)) - int(held(Qt::Key_Down, Qt::Key_S));
  const int left = int(held(Qt::Key_Left, Qt::Key_A)) - int(held(Qt::Key_Right, Qt::Key_D));
  return {forward * limits_.maxV, left * limits_.maxOmega};  // omega > 0 turns left
}

bool KeyboardTeleop::press(int key) {
  if (!isDrivingKey(key)) return false;
  const bool base = drivingBase(), panTilt = movingPanTilt();
  keys_.insert(key);
  update(base, panTilt);
  return true;
}

bool KeyboardTeleop::release(int key) {
  if (!keys_.count(key)) return false;
  const bool base = drivingBase(), panTilt = movingPanTilt();
  keys_.erase(key);
  update(base, panTilt);
  return true;
}

void KeyboardTeleop::releaseAll() {
  const bool base = drivingBase(), panTilt = movingPanTilt();
  keys_.clear();
  update(base, panTilt);
}

void KeyboardTeleop::setLimits(const TeleopLimits& limits) {
  limits_ = limits;
  update(drivingBase(), movingPanTilt());
}

void KeyboardTeleop::update(bool baseBefore, bool panTiltBefore) {
  if (drivingBase())
    emit twistHeld(twist());
  else if (baseBefore)
    emit twistReleased();

  if (movingPanTilt()) {
    const int pan = int(keys_.count(Qt::Key_J) > 0) - int(keys_.count(Qt::Key_L) > 0);
    const int tilt = int(keys_.count(Qt::Key_I) > 0) - int(keys_.count(Qt::Key_K) > 0);
    emit panTiltHeld(pan * limits_.panRate, tilt * limits_.tiltRate);  // pan > 0 turns left
  } else if (panTiltBefore) {
    emit panTiltReleased();
  }
}

}  // namespace visnav::ui
