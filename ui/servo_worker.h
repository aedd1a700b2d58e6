#pragma once
// The worker-thread side of ServoSession (private to it): owns the ServoLoop and the run timer.

#include <QObject>
#include <QTimer>
#include <atomic>
#include <memory>

#include "servo_session.h"

namespace visnav::ui {

class ServoWorker : public QObject {
  Q_OBJECT
 public:
  ServoWorker(RendererFactory factory, std::filesystem::path textureDir,
              std::shared_ptr<std::atomic<bool>> stopRequested);

  ServoLoop& loop() { return loop_; }
  bool loaded() const { return loaded_; }
  void setLoaded() { loaded_ = true; }
  void start(bool paced);
  void stop();
  /// One iteration and its update; stops the run when it finishes.
  void stepOnce();
  void publishSetup();
  void publishPreview();

 signals:
  void setupChanged(const visnav::ui::ServoSetupPtr& setup);
  void updated(const visnav::ui::ServoUpdatePtr& update);
  void captured(const visnav::ui::ReferenceCapturePtr& capture);
  void runningChanged(bool running);
  void failed(const QString& what);

 private:
  ServoLoop loop_;
  QTimer timer_;
  std::shared_ptr<std::atomic<bool>> stopRequested_;
  bool loaded_ = false;
};

}  // namespace visnav::ui
