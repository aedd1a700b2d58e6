#include "scene_view_3d.h"

#include <QAction>
#include <QLabel>
#include <QMouseEvent>
#include <QToolBar>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "themed_icon.h"

namespace visnav::ui {

namespace {
constexpr double kRadPerPx = 0.008;    // orbit sensitivity
constexpr double kTargetHeight = 0.5;  // m; the robot's middle, not its wheels
}  // namespace

SceneView3D::SceneView3D(std::shared_ptr<sim::RenderBackend> renderer, QWidget* parent)
    : QWidget(parent), view_(new ImageView(this)), info_(new QLabel(this)) {
  auto* bar = new QToolBar(this);
  bar->setIconSize(QSize(fontMetrics().height(), fontMetrics().height()));
  bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  follow_ = bar->addAction(themedIcon(":/icons/follow.svg"), tr("Follow robot"));
  follow_->setCheckable(true);
  follow_->setChecked(true);
  follow_->setToolTip(tr("Keep the robot at the centre of the 3D view"));
  topDown_ = bar->addAction(themedIcon(":/icons/top_down.svg"), tr("Top-down"));
  topDown_->setCheckable(true);
  topDown_->setToolTip(tr("Look straight down on the robot (toggle)"));
  resetView_ = bar->addAction(themedIcon(":/icons/reset_view.svg"), tr("Reset view"));
  resetView_->setToolTip(tr("Back to the default viewpoint behind the robot (double-click)"));
  auto* spacer = new QWidget(bar);
  spacer->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  bar->addWidget(spacer);
  info_->setTextFormat(Qt::PlainText);
  bar->addWidget(info_);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(bar);
  layout->addWidget(view_, 1);
  view_->installEventFilter(this);
  view_->setToolTip(
      tr("Drag: orbit · right-drag or Shift+drag: pan · wheel: zoom · "
         "double-click: reset view"));
  view_->setCursor(Qt::OpenHandCursor);

  connect(follow_, &QAction::toggled, this, &SceneView3D::setFollowRobot);
  connect(topDown_, &QAction::toggled, this, &SceneView3D::setTopDown);
  connect(resetView_, &QAction::triggered, this, &SceneView3D::resetView);

  if (!renderer) {
    view_->setPlaceholder(tr("No 3D view: this session has no render service."));
    return;
  }
  view_->setPlaceholder(tr("Rendering the 3D view…"));
  worker_ = std::make_unique<SceneRenderWorker>(std::move(renderer));
  connect(worker_.get(), &SceneRenderWorker::rendered, this, &SceneView3D::onRendered);
  connect(worker_.get(), &SceneRenderWorker::failed, this, &SceneView3D::onFailed);
}

SceneView3D::~SceneView3D() = default;

geometry::CameraIntrinsics SceneView3D::renderIntrinsics() const {
  const double dpr = devicePixelRatioF();
  double w = std::max(1.0, view_->width() * dpr), h = std::max(1.0, view_->height() * dpr);
  const double shrink = std::min(1.0, kMaxRenderSide / std::max(w, h)) * kRenderScales[scaleLevel_];
  // Multiples of 16 pixels: resizing the window re-creates the render target less often.
  const auto quantised = [](double v) {
    return std::max(16, static_cast<int>(std::lround(v / 16.0)) * 16);
  };
  geometry::CameraIntrinsics k;
  k.width = quantised(w * shrink);
  k.height = quantised(h * shrink);
  k.fy = 0.5 * k.height / std::tan(0.5 * kVerticalFovDeg * std::numbers::pi / 180.0);
  k.fx = k.fy;
  k.cx = 0.5 * (k.width - 1);
  k.cy = 0.5 * (k.height - 1);
  return k;
}

void SceneView3D::requestRender() {
  if (!worker_ || worker_->unsupported() || !isVisible()) return;
  SceneViewRequest r;
  r.wMv = camera_.wMv();
  r.view = renderIntrinsics();
  worker_->request(r);
}

void SceneView3D::cameraChanged() {
  requestRender();
}

void SceneView3D::warmUp() {
  if (!worker_) return;
  SceneViewRequest r;
  r.wMv = camera_.wMv();
  r.view = renderIntrinsics();
  worker_->renderNow(r);
}

void SceneView3D::showTelemetry(const TelemetryPtr& t) {
  if (!t) return;
  const geometry::RobotPose pose = t->groundTruth ? t->groundTruth->pose : t->odometry.pose;
  const bool moved =
      !robot_ || std::abs(pose.x - robot_->x) > 1e-4 || std::abs(pose.z - robot_->z) > 1e-4 ||
      std::abs(pose.theta - robot_->theta) > 1e-4 || std::abs(t->panTilt.pan - pan_) > 1e-4 ||
      std::abs(t->panTilt.tilt - tilt_) > 1e-4;
  robot_ = pose;
  if (worker_ && t->rateHz > 0)  // yield the render thread to the cameras while the engine lags
    worker_->setMinIntervalMs(t->rateHz < 0.85 * nominalRateHz_
                                  ? SceneRenderWorker::kBusyIntervalMs
                                  : SceneRenderWorker::kMinIntervalMs);
  pan_ = t->panTilt.pan;
  tilt_ = t->panTilt.tilt;
  if (follow_->isChecked()) camera_.target = {pose.x, kTargetHeight, pose.z};
  if (moved || !showsScene_) requestRender();
}

void SceneView3D::setFollowRobot(bool on) {
  if (follow_->isChecked() != on) follow_->setChecked(on);  // re-enters through toggled
  if (on && robot_) camera_.target = {robot_->x, kTargetHeight, robot_->z};
  cameraChanged();
}

void SceneView3D::setTopDown(bool on) {
  if (topDown_->isChecked() != on) {
    topDown_->setChecked(on);
    return;
  }
  if (on) {
    pitchBeforeTopDown_ = camera_.pitch;
    distanceBeforeTopDown_ = camera_.distance;
    camera_.pitch = OrbitCamera::kMaxPitch;
    camera_.distance = std::max(camera_.distance, 10.0);
  } else {
    camera_.pitch = pitchBeforeTopDown_;
    camera_.distance = distanceBeforeTopDown_;
  }
  cameraChanged();
}

void SceneView3D::resetView() {
  {
    const QSignalBlocker block(topDown_);
    topDown_->setChecked(false);
  }
  const OrbitCamera defaults;
  camera_.pitch = defaults.pitch;
  camera_.distance = defaults.distance;
  camera_.yaw = robot_ ? robot_->theta + std::numbers::pi : defaults.yaw;  // behind the robot
  setFollowRobot(true);
}

bool SceneView3D::eventFilter(QObject* watched, QEvent* event) {
  if (watched != view_) return false;
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      auto* e = static_cast<QMouseEvent*>(event);
      dragButton_ = (e->button() == Qt::LeftButton && (e->modifiers() & Qt::ShiftModifier))
                        ? Qt::RightButton
                        : e->button();
      lastMouse_ = e->position();
      view_->setCursor(Qt::ClosedHandCursor);
      return true;
    }
    case QEvent::MouseMove: {
      auto* e = static_cast<QMouseEvent*>(event);
      if (dragButton_ == Qt::NoButton) return false;
      const QPointF d = e->position() - lastMouse_;
      lastMouse_ = e->position();
      if (dragButton_ == Qt::LeftButton) {
        camera_.orbit(-d.x() * kRadPerPx, d.y() * kRadPerPx);
        if (topDown_->isChecked() && camera_.pitch < OrbitCamera::kMaxPitch) {
          const QSignalBlocker block(topDown_);
          topDown_->setChecked(false);
        }
      } else {
        const auto k = renderIntrinsics();
        const double scale = k.height / std::max(1.0, double(view_->height()));
        camera_.pan(d.x() * scale, d.y() * scale, k.fy);
        if (follow_->isChecked()) {
          const QSignalBlocker block(follow_);
          follow_->setChecked(false);  // panning away from the robot ends following
        }
      }
      cameraChanged();
      return true;
    }
    case QEvent::MouseButtonRelease:
      dragButton_ = Qt::NoButton;
      view_->setCursor(Qt::OpenHandCursor);
      return true;
    case QEvent::MouseButtonDblClick:
      resetView();
      return true;
    case QEvent::Wheel: {
      auto* e = static_cast<QWheelEvent*>(event);
      camera_.zoom(e->angleDelta().y() / 120.0);
      cameraChanged();
      return true;
    }
    case QEvent::Resize:
    case QEvent::Show:
      requestRender();
      return false;
    default:
      return false;
  }
}

void SceneView3D::onRendered(const QImage& image, double ms) {
  showsScene_ = true;
  view_->setImage(image);
  // The first render also builds the render target and compiles the robot and frusta: no guide.
  if (++rendersShown_ > 1) {
    if (ms > kSlowRenderMs && scaleLevel_ + 1 < std::size(kRenderScales))
      ++scaleLevel_;
    else if (ms < kFastRenderMs && scaleLevel_ > 0)
      --scaleLevel_;
  }
  info_->setText(tr("%1 ms").arg(ms, 0, 'f', 0));
  info_->setToolTip(tr("Time of the last 3D view render"));
}

void SceneView3D::onFailed(const QString& message, bool permanent) {
  showsScene_ = false;
  if (permanent)
    view_->setPlaceholder(tr("3D view unavailable\n\n%1\n\nThe camera panels still show what the "
                             "robot sees.")
                              .arg(message));
  else
    view_->setPlaceholder(tr("3D view render failed: %1").arg(message));
}

}  // namespace visnav::ui
