#pragma once
// A live camera of the robot ("pantilt" or "omni"): its newest frame from each telemetry
// snapshot, scaled to fit keeping the aspect ratio, with a readout of the frame rate (frames
// with a new sequence number over the last second of clock time) and the latency: the engine
// clock when the frame reaches the panel minus the frame's acquisition stamp (without a clock,
// the telemetry snapshot's time). Overlays are added with addOverlay().

#include <QWidget>
#include <deque>
#include <functional>

#include "image_view.h"
#include "telemetry_ptr.h"

class QLabel;

namespace visnav::ui {

class CameraPanel : public QWidget {
  Q_OBJECT
 public:
  /// `engineClock` reads the engine's clock (EngineBridge::engineTime); may be empty.
  CameraPanel(QString camera, std::function<hardware::Time()> engineClock = {},
              QWidget* parent = nullptr);

  const QString& camera() const { return camera_; }
  ImageView& view() { return *view_; }
  int addOverlay(ImageOverlay overlay) { return view_->addOverlay(std::move(overlay)); }
  double framesPerSecond() const { return fps_; }
  double latencyMs() const { return latencyMs_; }

 public slots:
  void showTelemetry(const visnav::ui::TelemetryPtr& telemetry);

 private:
  QString camera_;
  std::function<hardware::Time()> clock_;
  ImageView* view_;
  QLabel* readout_;
  std::uint64_t lastSequence_ = 0;
  bool haveFrame_ = false;
  std::deque<hardware::Time> stamps_;
  double fps_ = 0, latencyMs_ = 0;
};

}  // namespace visnav::ui
