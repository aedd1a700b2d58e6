#include "perception_panel.h"

#include <QAction>
#include <QDialog>
#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QPainter>
#include <QSettings>
#include <QToolBar>
#include <QVBoxLayout>
#include <cmath>

#include "camera_panel.h"
#include "image_view.h"
#include "perception_control.h"
#include "perception_overlays.h"
#include "perception_settings_page.h"
#include "status_colours.h"
#include "visnav/vision/vision_error.h"

namespace visnav::ui {

namespace {
const QString kOverlayPrefix = QStringLiteral("perception/v1/overlay/");
const QColor kFlowColour(120, 255, 120);

QString extractorName(vision::ExtractorKind k) {
  return QString::fromStdString(vision::toString(k)).toUpper();
}
}  // namespace

PerceptionPanel::PerceptionPanel(std::shared_ptr<app::PerceptionControl> control,
                                 QSettings& settings, CameraPanel* panTiltCamera, QWidget* parent)
    : QWidget(parent),
      control_(std::move(control)),
      settings_(settings),
      panTilt_(panTiltCamera),
      bar_(new QToolBar(this)),
      left_(new ImageView(this)),
      frontal_(new ImageView(this)),
      right_(new ImageView(this)),
      status_(new QLabel(this)),
      error_(new QLabel(this)) {
  setObjectName("perceptionPanel");
  keypoints_ =
      toggle("keypoints", tr("&Keypoints"),
             tr("Features of the pan-tilt image: scale circle and orientation tick"), true);
  matches_ = toggle("matches", tr("&Matches"),
                    tr("Matches of the pan-tilt features against the reference view"), true);
  flow_ = toggle("flow", tr("&Flow"), tr("Optical flow vectors (rotation purged)"), true);
  ttcGrid_ = toggle("ttcGrid", tr("&TTC grid"),
                    tr("Time-to-contact grid over the frontal view: ttc (s) and confidence per "
                       "cell, coloured by ttc × confidence, the chosen heading marked"),
                    true);
  reference_ = new QAction(tr("Set &reference view"), this);
  reference_->setObjectName("perceptionSetReference");
  reference_->setToolTip(tr("Match against the pan-tilt camera's next features from now on"));
  connect(reference_, &QAction::triggered, this, [this] {
    if (control_) control_->useNextFeaturesAsReference();
  });
  settingsAction_ = new QAction(tr("Perception &settings…"), this);
  settingsAction_->setObjectName("perceptionSettings");
  connect(settingsAction_, &QAction::triggered, this, &PerceptionPanel::showSettings);
  for (auto* a : {keypoints_, matches_, flow_, ttcGrid_}) bar_->addAction(a);
  bar_->addSeparator();
  bar_->addAction(reference_);
  bar_->addAction(settingsAction_);
  bar_->setToolButtonStyle(Qt::ToolButtonTextOnly);
  const int h = fontMetrics().height();
  bar_->setIconSize(QSize(h, h));

  auto* layout = new QVBoxLayout(this);
  const int m = h / 4;
  layout->setContentsMargins(m, m, m, m);
  layout->setSpacing(m);
  layout->addWidget(bar_);
  auto* views = new QHBoxLayout;
  views->setSpacing(m);
  // As seen from the robot: its left peripheral view on the left (fig. 3.5).
  views->addWidget(left_, 1);
  views->addWidget(frontal_, 2);
  views->addWidget(right_, 1);
  for (auto* v : {left_, frontal_, right_}) v->setMinimumSize(h * 4, h * 2);
  left_->setToolTip(tr("Left peripheral view (azimuth +75°)"));
  frontal_->setToolTip(tr("Frontal view (75° opening) with the time-to-contact grid"));
  right_->setToolTip(tr("Right peripheral view (azimuth −75°)"));
  layout->addLayout(views, 1);
  status_->setTextFormat(Qt::PlainText);
  status_->setWordWrap(true);
  status_->setObjectName("perceptionReadout");
  layout->addWidget(status_);
  error_->setTextFormat(Qt::PlainText);
  error_->setWordWrap(true);
  error_->setObjectName("perceptionError");
  error_->setStyleSheet(status::badgeStyle(status::emergencyRed()));
  error_->hide();
  layout->addWidget(error_);

  const QString off = control_ ? tr("Perception starts when this panel is shown")
                               : tr("No perception in this session");
  for (auto* v : {left_, frontal_, right_}) v->setPlaceholder(off);
  status_->setText(control_ ? tr("waiting for perception…") : off);
  if (control_) {
    try {
      control_->setSettings(PerceptionSettingsPage::load(settings_));
    } catch (const vision::VisionError&) {
      // load() returns valid settings; keep the defaults otherwise
    }
  }

  // Overlays on the views of this panel.
  frontal_->addOverlay([this](QPainter& p, const ImageOverlayContext& ctx) {
    const auto f = perceptionOf(ctx.telemetry);
    if (!f || !f->motion || !f->motion->omni) return;
    if (ttcGrid_->isChecked()) paintTtcGrid(p, f->motion->ttc, ctx.imageSize);
    if (flow_->isChecked()) paintFlow(p, f->motion->frontalFlow, kFlowColour);
  });
  for (auto* v : {left_, right_}) {
    const bool isLeft = v == left_;
    v->addOverlay([this, isLeft](QPainter& p, const ImageOverlayContext& ctx) {
      const auto f = perceptionOf(ctx.telemetry);
      if (!f || !f->motion || !f->motion->omni) return;
      if (flow_->isChecked())
        paintFlow(p, isLeft ? f->motion->leftFlow : f->motion->rightFlow, kFlowColour);
      if (ttcGrid_->isChecked())
        paintPeripheralTtc(p, isLeft ? f->motion->leftTtc : f->motion->rightTtc, ctx.imageSize);
    });
  }
  // Overlays on the pan-tilt camera panel.
  if (panTilt_)
    panTilt_->addOverlay([this](QPainter& p, const ImageOverlayContext& ctx) {
      const auto f = perceptionOf(ctx.telemetry);
      if (!f) return;
      if (flow_->isChecked() && f->motion && f->motion->panTilt)
        paintFlow(p, f->motion->panTiltFlow, kFlowColour);
      if (!f->features ||
          f->features->imageSize != cv::Size(ctx.imageSize.width(), ctx.imageSize.height()))
        return;
      if (matches_->isChecked()) paintMatches(p, *f->features);
      if (keypoints_->isChecked()) paintKeypoints(p, f->features->features);
    });
  updateRequirement();
}

PerceptionPanel::~PerceptionPanel() {
  if (control_) control_->require("gui", false);
}

QAction* PerceptionPanel::toggle(const QString& key, const QString& text, const QString& tip,
                                 bool on) {
  auto* a = new QAction(text, this);
  a->setObjectName("perceptionOverlay_" + key);
  a->setCheckable(true);
  a->setToolTip(tip);
  a->setChecked(settings_.value(kOverlayPrefix + key, on).toBool());
  connect(a, &QAction::toggled, this, [this, key](bool checked) {
    settings_.setValue(kOverlayPrefix + key, checked);
    updateRequirement();
    for (auto* v : {left_, frontal_, right_}) v->update();
    if (panTilt_) panTilt_->view().update();
  });
  return a;
}

void PerceptionPanel::populateMenu(QMenu* menu) const {
  for (auto* a : {keypoints_, matches_, flow_, ttcGrid_}) menu->addAction(a);
  menu->addSeparator();
  menu->addAction(reference_);
  menu->addAction(settingsAction_);
}

void PerceptionPanel::updateRequirement() {
  const bool overlays = keypoints_->isChecked() || matches_->isChecked() || flow_->isChecked();
  const bool was = required_;
  required_ = control_ && (isVisible() || (overlays && panTilt_ && panTilt_->isVisible()));
  if (control_) control_->require("gui", required_);
  if (was != required_ && control_ && !frontal_->hasImage())
    for (auto* v : {left_, frontal_, right_})
      v->setPlaceholder(required_ ? tr("waiting for perception…")
                                  : tr("Perception starts when this panel is shown"));
}

void PerceptionPanel::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  updateRequirement();
}

void PerceptionPanel::hideEvent(QHideEvent* event) {
  QWidget::hideEvent(event);
  updateRequirement();
}

PerceptionSettingsPage* PerceptionPanel::settingsPage() {
  if (!page_) {
    settingsDialog_ = new QDialog(this);
    settingsDialog_->setObjectName("perceptionSettingsDialog");
    settingsDialog_->setWindowTitle(tr("Perception settings"));
    auto* layout = new QVBoxLayout(settingsDialog_);
    page_ = new PerceptionSettingsPage(settings_, settingsDialog_);
    layout->addWidget(page_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, settingsDialog_);
    connect(buttons, &QDialogButtonBox::rejected, settingsDialog_, &QDialog::close);
    layout->addWidget(buttons);
    connect(page_, &PerceptionSettingsPage::settingsChanged, this,
            [this](const vision::PerceptionSettings& s) {
              if (!control_) return;
              try {
                control_->setSettings(s);
              } catch (const vision::VisionError& e) {
                status_->setText(QString::fromUtf8(e.what()));
              }
            });
  }
  return page_;
}

void PerceptionPanel::showSettings() {
  settingsPage();
  settingsDialog_->show();
  settingsDialog_->raise();
}

QString PerceptionPanel::readout() const {
  return status_->text();
}

QString PerceptionPanel::errorText() const {
  return error_->isHidden() ? QString() : error_->text();
}

void PerceptionPanel::showTelemetry(const TelemetryPtr& t) {
  updateRequirement();  // the pan-tilt panel may have been shown or hidden
  const auto f = perceptionOf(t);
  if (!f) {
    if (frame_) {
      frame_.reset();
      for (auto* v : {left_, frontal_, right_})
        v->setPlaceholder(required_ ? tr("waiting for perception…") : tr("Perception is off"));
    }
    return;
  }
  if (f->number == shownNumber_) return;
  shownNumber_ = f->number;
  frame_ = f;
  if (!f->ok()) {
    error_->setText(
        tr("Perception refused the image of the “%1” camera: %2")
            .arg(QString::fromStdString(f->errorCamera), QString::fromStdString(f->error)));
    error_->show();
  } else {
    error_->hide();
  }
  if (f->motion && f->motion->omni) {
    left_->setImage(imageFromBgr(f->motion->left), t);
    frontal_->setImage(imageFromBgr(f->motion->frontal), t);
    right_->setImage(imageFromBgr(f->motion->right), t);
  }
  QStringList parts;
  if (const auto& fp = f->features) {
    parts << tr("%1: %2 features (%3 ms)")
                 .arg(extractorName(fp->features.kind))
                 .arg(fp->features.size())
                 .arg(fp->extractMs, 0, 'f', 0);
    if (fp->reference)
      parts << tr("%1 matches (%2 ms)%3")
                   .arg(fp->matches.size())
                   .arg(fp->matchMs, 0, 'f', 1)
                   .arg(fp->rotationDeg ? tr(", rotation %1°").arg(*fp->rotationDeg, 0, 'f', 1)
                                        : QString());
    else
      parts << tr("no reference view");
  }
  if (const auto& m = f->motion; m && m->omni) {
    const auto& ttc = m->ttc;
    if (ttc.headingColumn >= 0)
      parts << tr("heading %1° (column %2)")
                   .arg(ttc.headingRad * 180.0 / M_PI, 0, 'f', 0)
                   .arg(ttc.headingColumn + 1);
    else
      parts << tr("no free column: turn around");
    parts << tr("views %1 · flow %2 · ttc %3 ms")
                 .arg(m->viewsMs, 0, 'f', 1)
                 .arg(m->flowMs + m->panTiltFlowMs, 0, 'f', 1)
                 .arg(m->ttcMs, 0, 'f', 1);
  }
  status_->setText(parts.isEmpty() ? tr("waiting for perception…")
                                   : parts.join(QStringLiteral("   ")));
}

}  // namespace visnav::ui
