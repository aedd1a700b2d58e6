#pragma once
// The banner shown across the window while an emergency stop (or a safe stop after a device
// fault) is latched: what happened and the one control that clears it, "Resume"
// (engine::Resume). Nothing else resumes.

#include <QFrame>

#include "telemetry_ptr.h"

class QLabel;
class QPushButton;

namespace visnav::ui {

class EStopBanner : public QFrame {
  Q_OBJECT
 public:
  explicit EStopBanner(QWidget* parent = nullptr);

  QPushButton* resumeButton() const { return resume_; }
  /// Update the text from a snapshot; returns whether a stop is latched.
  bool showTelemetry(const TelemetryPtr& telemetry);

 signals:
  void resumeRequested();

 private:
  QLabel* text_;
  QPushButton* resume_;
};

}  // namespace visnav::ui
