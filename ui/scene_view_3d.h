#pragma once
// The 3D scene view: the world and the robot seen from a free viewpoint, rendered by the render
// service (RenderBackend::renderSceneView, with the robot's camera frusta) on a worker thread
// and shown as an image, so the view works on every Qt platform, offscreen included.
// Mouse: left-drag orbits, right/middle-drag (or Shift+left) pans, the wheel zooms,
// double-click resets. "Follow robot" keeps the robot at the centre; "Top-down" looks straight
// down. With a renderer that has no 3D view, a placeholder says so.

#include <QWidget>
#include <memory>
#include <optional>

#include "image_view.h"
#include "orbit_camera.h"
#include "scene_render_worker.h"
#include "telemetry_ptr.h"

class QAction;
class QLabel;

namespace visnav::ui {

class SceneView3D : public QWidget {
  Q_OBJECT
 public:
  static constexpr double kVerticalFovDeg = 55.0;
  static constexpr int kMaxRenderSide = 800;  ///< pixels; larger views are upscaled
  /// Render resolution steps (fractions of the capped view size), picked from the last render
  /// time so a render stays short (the simulated cameras share the render thread).
  static constexpr double kRenderScales[] = {1.0, 0.75, 0.5, 0.35};
  static constexpr double kSlowRenderMs = 45.0, kFastRenderMs = 18.0;

  explicit SceneView3D(std::shared_ptr<sim::RenderBackend> renderer, QWidget* parent = nullptr);
  ~SceneView3D() override;

  QAction* followAction() const { return follow_; }
  QAction* topDownAction() const { return topDown_; }
  QAction* resetViewAction() const { return resetView_; }
  const OrbitCamera& camera() const { return camera_; }
  ImageView& view() { return *view_; }
  /// True once a rendered scene (not a placeholder) is on screen.
  bool showsScene() const { return showsScene_; }
  /// Render the current view once, now, in this thread (start-up, before the engine runs).
  void warmUp();
  /// The engine's nominal cycle rate; below 85 % of it the 3D view renders less often.
  void setEngineNominalRate(double hz) { nominalRateHz_ = hz; }
  /// The size and focal length the next render asks for.
  geometry::CameraIntrinsics renderIntrinsics() const;

 public slots:
  void showTelemetry(const visnav::ui::TelemetryPtr& telemetry);
  void setFollowRobot(bool on);
  void setTopDown(bool on);
  void resetView();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void requestRender();
  void cameraChanged();
  void onRendered(const QImage& image, double ms);
  void onFailed(const QString& message, bool permanent);

  ImageView* view_;
  QLabel* info_;
  QAction *follow_, *topDown_, *resetView_;
  std::unique_ptr<SceneRenderWorker> worker_;
  OrbitCamera camera_;
  double pitchBeforeTopDown_ = camera_.pitch, distanceBeforeTopDown_ = camera_.distance;
  std::optional<geometry::RobotPose> robot_;
  double pan_ = 0, tilt_ = 0;
  QPointF lastMouse_;
  Qt::MouseButton dragButton_ = Qt::NoButton;
  bool showsScene_ = false;
  std::size_t scaleLevel_ = 0;
  double nominalRateHz_ = 30.0;
  std::uint64_t rendersShown_ = 0;
};

}  // namespace visnav::ui
