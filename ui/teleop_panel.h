#pragma once
// Teleoperation: the on-screen joystick, the speed limits it and the keys use (v max in m/s,
// ω max in °/s), the commanded twist as the engine applied it, and pan/tilt sliders. The
// sliders pick a head angle (PanTiltGoto drives there with rate commands); while not dragged
// they follow the measured angles. Keys: see KeyboardTeleop.

#include <QWidget>

#include "joystick_widget.h"
#include "pan_tilt_goto.h"
#include "telemetry_ptr.h"
#include "teleop_limits.h"
#include "visnav/hardware/gamepad_mapping.h"

class QDoubleSpinBox;
class QLabel;
class QSlider;

namespace visnav::ui {

class TeleopPanel : public QWidget {
  Q_OBJECT
 public:
  explicit TeleopPanel(QWidget* parent = nullptr);

  JoystickWidget* joystick() const { return joystick_; }
  PanTiltGoto* panTiltGoto() const { return goto_; }
  QDoubleSpinBox* maxVBox() const { return maxV_; }
  QDoubleSpinBox* maxOmegaBox() const { return maxOmega_; }
  QSlider* panSlider() const { return pan_; }
  QSlider* tiltSlider() const { return tilt_; }
  QLabel* gamepadLabel() const { return gamepad_; }
  TeleopLimits limits() const;
  void setLimits(const TeleopLimits& limits);

 public slots:
  void showTelemetry(const visnav::ui::TelemetryPtr& telemetry);
  /// The gamepad readout: connected or not, dead-man, what it commands.
  void showGamepad(const visnav::hardware::GamepadCommand& command, const QString& padName);

 signals:
  void limitsChanged(visnav::ui::TeleopLimits limits);

 private:
  QWidget* buildSpeedBox();
  QWidget* buildPanTiltBox();
  void emitLimits();

  JoystickWidget* joystick_;
  PanTiltGoto* goto_;
  QDoubleSpinBox *maxV_ = nullptr, *maxOmega_ = nullptr;
  QLabel *commanded_ = nullptr, *teleopState_ = nullptr, *gamepad_ = nullptr;
  QSlider *pan_ = nullptr, *tilt_ = nullptr;
  QLabel *panValue_ = nullptr, *tiltValue_ = nullptr;
};

}  // namespace visnav::ui
