#pragma once
// The status bar of the operator window: engine rate, odometry pose, ground-truth pose (sim
// only, labelled "sim truth"), collision flag and one colour-coded badge per device, all
// permanent (right-hand side); a device badge reads "name rate Hz · latency ms" (calls per second
// over the last second, duration of its last call); showMessage() on the left is for transient
// messages such as a saved layout that could not be restored. Readouts refresh at most 10 times a
// second.

#include <QStatusBar>
#include <map>

#include "telemetry_ptr.h"

class QLabel;
class QHBoxLayout;

namespace visnav::ui {

class OperatorStatusBar : public QStatusBar {
  Q_OBJECT
 public:
  explicit OperatorStatusBar(QWidget* parent = nullptr);
  /// The rate badge turns amber below 85 % of this.
  void setEngineNominalRate(double hz) { nominalRateHz_ = hz; }

  QString rateText() const;
  QString odometryText() const;
  QString truthText() const;
  QString collisionText() const;
  /// "ok" / "fault" per device name, as the badges show.
  std::map<QString, bool> deviceOk() const { return deviceOk_; }
  /// A device's badge text ("base 30 Hz · 0.1 ms"; empty for an unknown device).
  QString deviceText(const QString& name) const;
  /// A device's call rate over the last second (0 before the first second).
  double deviceRateHz(const QString& name) const;

 public slots:
  void showTelemetry(const visnav::ui::TelemetryPtr& telemetry);

 private:
  QLabel* addReadout(const QString& sample, const QString& tip);
  void setBadge(QLabel* label, const QString& text, const QColor& colour);

  QLabel *rate_, *odometry_, *truth_, *collision_;
  QWidget* devicesBox_;
  QHBoxLayout* devicesLayout_;
  std::map<QString, QLabel*> devices_;
  std::map<QString, bool> deviceOk_;
  struct RateWindow {
    hardware::Time start{0};
    std::uint64_t calls = 0;
    double hz = 0.0;
  };
  std::map<QString, RateWindow> rates_;
  double nominalRateHz_ = 30.0;
  hardware::Time lastRefresh_{-1'000'000'000'000};
};

}  // namespace visnav::ui
