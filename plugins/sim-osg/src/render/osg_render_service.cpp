// The OSG render service: one render thread owns the GL context, the scene graph and the
// cameras; every public method enqueues a job on it and waits (render_thread.h).

#include "osg_render_service.h"

#include <chrono>
#include <mutex>

#include "gl_context.h"
#include "omni_renderer.h"
#include "perspective_renderer.h"
#include "render_thread.h"
#include "scene_view_renderer.h"
#include "scene_viewer.h"
#include "world_scene.h"

namespace visnav::simosg {

namespace {

/// Everything that lives on the render thread, in construction order (the GL context first,
/// destroyed last, so scene and cameras release their GL objects while it is current).
struct RenderState {
  std::unique_ptr<GlContext> gl;
  WorldScene scene;
  SceneViewer viewer;
  PerspectiveRenderer perspective;
  OmniRenderer omni;
  SceneViewRenderer sceneView;

  explicit RenderState(const sim::World& world)
      : gl(createGlContext()),
        scene(world),
        viewer(gl->graphicsContext()),
        perspective(viewer, scene.root()),
        omni(viewer, scene.root()),
        sceneView(viewer, scene.root(), world) {}
};

class OsgRenderService final : public sim::RenderBackend {
 public:
  explicit OsgRenderService(const sim::World& world) {
    thread_.call([&] {
      state_ = std::make_unique<RenderState>(world);
      platform_ = state_->gl->description();
    });
  }

  ~OsgRenderService() override {
    thread_.call([&] { state_.reset(); });
  }

  std::string platform() const override { return platform_; }

  cv::Mat renderPerspective(const Eigen::Isometry3d& wMc,
                            const geometry::CameraIntrinsics& k) override {
    return thread_.call(
        [&] { return timed(perspectiveStats_, [&] { return state_->perspective.render(wMc, k); }); },
        RenderThread::Priority::Camera);
  }

  cv::Mat renderOmni(const Eigen::Isometry3d& wMo,
                     const geometry::ParabolicOmniModel& model) override {
    return thread_.call(
        [&] { return timed(omniStats_, [&] { return state_->omni.render(wMo, model); }); },
        RenderThread::Priority::Camera);
  }

  void setLight(std::size_t index, const sim::Light& light) override {
    thread_.call([&] { state_->scene.setLight(index, light); });
  }

  void setRobotPose(const geometry::RobotPose& wMr) override {
    thread_.call(  // called by the camera devices before each frame: camera priority
        [&] {
          state_->scene.setRobotPose(wMr);
          state_->sceneView.setRobotPose(wMr);
        },
        RenderThread::Priority::Camera);
  }

  void setPanTiltCameraPose(const Eigen::Isometry3d& wMc,
                            const geometry::CameraIntrinsics& k) override {
    thread_.call([&] { state_->sceneView.setPanTiltCamera(wMc, k); }, RenderThread::Priority::Camera);
  }

  cv::Mat renderSceneView(const Eigen::Isometry3d& wMv, const geometry::CameraIntrinsics& view,
                          const sim::SceneViewOptions& options) override {
    return thread_.call([&] {
      return timed(sceneViewStats_, [&] { return state_->sceneView.render(wMv, view, options); });
    });
  }

  sim::RenderStats sceneViewStats() const override {
    std::lock_guard lock(statsMutex_);
    return sceneViewStats_;
  }

  sim::RenderStats perspectiveStats() const override {
    std::lock_guard lock(statsMutex_);
    return perspectiveStats_;
  }

  sim::RenderStats omniStats() const override {
    std::lock_guard lock(statsMutex_);
    return omniStats_;
  }

 private:
  /// Run a render and record its wall time (render, readback and conversion).
  template <class Render>
  cv::Mat timed(sim::RenderStats& stats, Render&& render) {
    const auto start = std::chrono::steady_clock::now();
    cv::Mat image = render();
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::lock_guard lock(statsMutex_);
    stats.lastMs = ms;
    ++stats.frames;
    return image;
  }

  mutable std::mutex statsMutex_;
  sim::RenderStats perspectiveStats_, omniStats_, sceneViewStats_;
  std::string platform_;
  std::unique_ptr<RenderState> state_;  // touched on the render thread only
  RenderThread thread_;                 // last: joined before the members above go
};

}  // namespace

std::unique_ptr<sim::RenderBackend> createOsgRenderService(const sim::World& world) {
  return std::make_unique<OsgRenderService>(world);
}

}  // namespace visnav::simosg
