#pragma once
// Moves the pan-tilt head to angles picked on the sliders. The engine takes joint rates only,
// so this is a proportional loop closed through telemetry:
//   rate = clamp(kGain * (target - measured), +-maxRate)   until |error| < kTolerance
// The rates are held through EngineBridge like any teleop input: if the UI freezes they lapse
// with the dead-man and the head stops.

#include <QObject>
#include <optional>

#include "visnav/hardware/devices.h"

namespace visnav::ui {

class PanTiltGoto : public QObject {
  Q_OBJECT
 public:
  static constexpr double kGain = 3.0;         ///< 1/s
  static constexpr double kTolerance = 0.004;  ///< rad (about 0.25 deg)
  static constexpr double kMaxPanRate = 1.0;   ///< rad/s
  static constexpr double kMaxTiltRate = 0.8;  ///< rad/s

  explicit PanTiltGoto(QObject* parent = nullptr) : QObject(parent) {}

  void setPanTarget(double pan);
  void setTiltTarget(double tilt);
  /// Stop moving to the target (another input took over, or e-stop).
  void cancel();
  bool active() const { return pan_ || tilt_; }
  /// One step of the loop with the newest measured joint state.
  void update(const hardware::PanTiltState& measured);

 signals:
  void ratesHeld(double panRate, double tiltRate);
  void released();

 private:
  std::optional<double> pan_, tilt_;
  bool holding_ = false;
};

}  // namespace visnav::ui
