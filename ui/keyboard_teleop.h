#pragma once
// Keyboard driving: which driving keys are held, turned into a twist and pan-tilt rates.
//   Up / W  forward      Down / S  backward      Left / A  turn left      Right / D  turn right
//   J / L   pan left / right                     I / K     tilt up / down
// Opposite keys cancel. The twist uses the current TeleopLimits; it is emitted when it changes
// and released when the last key goes up (or releaseAll() on focus loss).

#include <QObject>
#include <set>

#include "teleop_limits.h"
#include "visnav/geometry/robot_pose.h"

namespace visnav::ui {

class KeyboardTeleop : public QObject {
  Q_OBJECT
 public:
  explicit KeyboardTeleop(QObject* parent = nullptr) : QObject(parent) {}

  static bool isDrivingKey(int key);
  /// A driving key went down; false (and nothing happens) for any other key.
  bool press(int key);
  /// A driving key went up; false when it was not held.
  bool release(int key);
  /// Forget every held key (focus lost, e-stop); releases what was held.
  void releaseAll();
  void setLimits(const TeleopLimits& limits);
  bool drivingBase() const;
  bool movingPanTilt() const;
  geometry::Twist2D twist() const;

 signals:
  void twistHeld(visnav::geometry::Twist2D twist);
  void twistReleased();
  void panTiltHeld(double panRate, double tiltRate);
  void panTiltReleased();

 private:
  bool held(int a, int b) const { return keys_.count(a) || keys_.count(b); }
  void update(bool baseBefore, bool panTiltBefore);

  std::set<int> keys_;
  TeleopLimits limits_;
};

}  // namespace visnav::ui
