#pragma once
// The status bar of the operator window: engine rate, odometry pose, ground-truth pose (sim
// only, labelled "sim truth"), collision flag and one colour-coded badge per device, all
// permanent (right-hand side); showMessage() on the left is for transient messages such as a
// saved layout that could not be restored. Readouts refresh at most 10 times a second.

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
  double nominalRateHz_ = 30.0;
  hardware::Time lastRefresh_{-1'000'000'000'000};
};

}  // namespace visnav::ui
