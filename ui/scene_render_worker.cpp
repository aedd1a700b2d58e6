#include "scene_render_worker.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <typeinfo>

#include <QLoggingCategory>

#include "image_view.h"

Q_LOGGING_CATEGORY(lcSceneRender, "visnav.ui.scene", QtWarningMsg)

namespace visnav::ui {

SceneRenderWorker::SceneRenderWorker(std::shared_ptr<sim::RenderBackend> renderer, QObject* parent)
    : QObject(parent), renderer_(std::move(renderer)) {
  thread_ = std::thread([this] { run(); });
}

SceneRenderWorker::~SceneRenderWorker() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void SceneRenderWorker::request(const SceneViewRequest& r) {
  if (unsupported_.load() || !renderer_) return;
  {
    std::lock_guard lock(mutex_);
    pending_ = r;
  }
  wake_.notify_one();
}

void SceneRenderWorker::renderNow(const SceneViewRequest& r) {
  if (!unsupported_.load() && renderer_) renderOne(r);
}

double SceneRenderWorker::renderOne(const SceneViewRequest& r) {
  std::lock_guard lock(renderMutex_);
  const auto t0 = std::chrono::steady_clock::now();
  double ms = 0;
  try {
    const cv::Mat bgr = renderer_->renderSceneView(r.wMv, r.view, r.options);
    ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ++renders_;
    qCDebug(lcSceneRender, "3D view %dx%d rendered in %.1f ms", r.view.width, r.view.height, ms);
    emit rendered(imageFromBgr(bgr), ms);
  } catch (const std::logic_error& e) {
    // A plain logic_error is the interface's "this renderer has no operator 3D view".
    const bool permanent = typeid(e) == typeid(std::logic_error);
    if (permanent) unsupported_ = true;
    emit failed(QString::fromStdString(e.what()), permanent);
  } catch (const std::exception& e) {
    emit failed(QString::fromStdString(e.what()), false);
  }
  return ms;
}

void SceneRenderWorker::run() {
  using Clock = std::chrono::steady_clock;
  auto nextAllowed = Clock::now();
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [&] { return stop_ || pending_.has_value(); });
    if (stop_) return;
    // Space renders out; requests arriving meanwhile replace the pending one.
    if (wake_.wait_until(lock, nextAllowed, [&] { return stop_; })) return;
    SceneViewRequest r = *pending_;
    pending_.reset();
    lock.unlock();

    const double ms = renderOne(r);
    const auto spacing = std::max(std::chrono::duration<double, std::milli>(minIntervalMs_.load()),
                                  std::chrono::duration<double, std::milli>(3.0 * ms));
    nextAllowed = Clock::now() + std::chrono::duration_cast<Clock::duration>(spacing);
    lock.lock();
    if (unsupported_) pending_.reset();
  }
}

}  // namespace visnav::ui
