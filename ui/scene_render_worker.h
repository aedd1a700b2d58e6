#pragma once
// Renders the operator's 3D view off the UI thread. One worker thread asks the render service
// (RenderBackend::renderSceneView, which blocks until the render thread is done) for an image.
// Requests coalesce: a new request replaces one that has not started, so nothing queues up
// however fast the UI asks. The render service also renders the simulated cameras, whose grabs
// have a deadline in the engine and set its cycle time; so renders are spaced by at least
// minIntervalMs() and by three times the last render's time: the 3D view takes at most a
// quarter of the render thread, and a camera waits for at most one (short) 3D render. Results
// come back as queued signals.

#include <QImage>
#include <QObject>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "visnav/sim/render_backend.h"

namespace visnav::ui {

struct SceneViewRequest {
  Eigen::Isometry3d wMv = Eigen::Isometry3d::Identity();
  geometry::CameraIntrinsics view;
  sim::SceneViewOptions options;
};

class SceneRenderWorker : public QObject {
  Q_OBJECT
 public:
  static constexpr int kMinIntervalMs = 80;    ///< at most ~12 renders per second
  static constexpr int kBusyIntervalMs = 250;  ///< while the engine misses its rate

  explicit SceneRenderWorker(std::shared_ptr<sim::RenderBackend> renderer,
                             QObject* parent = nullptr);
  /// Waits for a render in progress, then joins the thread.
  ~SceneRenderWorker() override;

  /// Render once in the calling thread and emit the result (queued like any render). For the
  /// start-up, before the engine runs: the render service's first scene view builds its render
  /// target and compiles the robot and frusta, which would otherwise delay a camera grab.
  void renderNow(const SceneViewRequest& r);
  /// Replace the pending request (thread-safe).
  void request(const SceneViewRequest& r);
  /// True once the renderer said it has no 3D view (std::logic_error); requests are dropped.
  bool unsupported() const { return unsupported_.load(); }
  std::uint64_t rendersDone() const { return renders_.load(); }
  /// Least time between two renders (thread-safe); the 3D view raises it while the engine is
  /// short of its cycle rate, so the cameras get the render thread.
  void setMinIntervalMs(int ms) { minIntervalMs_.store(ms); }
  int minIntervalMs() const { return minIntervalMs_.load(); }

 signals:
  void rendered(QImage image, double milliseconds);
  void failed(QString message, bool permanent);

 private:
  void run();
  /// One render and its signals; false when the renderer has no 3D view.
  double renderOne(const SceneViewRequest& r);

  std::shared_ptr<sim::RenderBackend> renderer_;
  std::mutex mutex_;
  std::mutex renderMutex_;  ///< one render at a time, worker thread or renderNow
  std::condition_variable wake_;
  std::optional<SceneViewRequest> pending_;
  bool stop_ = false;
  std::atomic<bool> unsupported_{false};
  std::atomic<std::uint64_t> renders_{0};
  std::atomic<int> minIntervalMs_{kMinIntervalMs};
  std::thread thread_;
};

}  // namespace visnav::ui
