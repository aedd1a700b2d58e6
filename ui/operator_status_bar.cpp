#include "operator_status_bar.h"

#include <QHBoxLayout>
#include <QLabel>
#include <cmath>
#include <numbers>

#include "status_colours.h"

namespace visnav::ui {

namespace {
constexpr auto kRefresh = std::chrono::milliseconds(100);

QString poseText(const geometry::RobotPose& p) {
  return QStringLiteral("x %1 m  z %2 m  θ %3°")
      .arg(p.x, 6, 'f', 2)
      .arg(p.z, 6, 'f', 2)
      .arg(p.theta * 180.0 / std::numbers::pi, 6, 'f', 1);
}
}  // namespace

OperatorStatusBar::OperatorStatusBar(QWidget* parent) : QStatusBar(parent) {
  setSizeGripEnabled(true);
  rate_ = addReadout(tr("Engine 30.0 Hz · 99.9 ms"), tr("Engine cycle rate over the last second · "
                                                        "work time of the last cycle"));
  odometry_ = addReadout(tr("Odometry x -00.00 m  z -00.00 m  θ -000.0°"),
                         tr("Pose integrated from the wheel encoders (what controllers see)"));
  truth_ = addReadout(tr("Sim truth x -00.00 m  z -00.00 m  θ -000.0°"),
                      tr("Ground truth from the simulator — never seen by the controllers"));
  collision_ = addReadout(tr("COLLISION"), tr("Bumper / collision flag of the base"));
  devicesBox_ = new QWidget(this);
  devicesLayout_ = new QHBoxLayout(devicesBox_);
  devicesLayout_->setContentsMargins(0, 0, 0, 0);
  devicesLayout_->setSpacing(fontMetrics().height() / 4);
  addPermanentWidget(devicesBox_);
  truth_->hide();
}

QLabel* OperatorStatusBar::addReadout(const QString& sample, const QString& tip) {
  auto* l = new QLabel(this);
  l->setTextFormat(Qt::PlainText);
  l->setToolTip(tip);
  // Font-metric widths so numbers changing do not make the bar jitter.
  l->setMinimumWidth(fontMetrics().horizontalAdvance(sample) + fontMetrics().height());
  l->setAlignment(Qt::AlignCenter);
  addPermanentWidget(l);
  return l;
}

void OperatorStatusBar::setBadge(QLabel* label, const QString& text, const QColor& colour) {
  label->setText(text);
  const QString style = colour.isValid() ? status::badgeStyle(colour) : QString();
  if (label->styleSheet() != style) label->setStyleSheet(style);  // re-polishing is not free
  // A badge is bold with padding: wider than the plain sample its minimum width was measured
  // on, so the bar clipped "Engine" to "ngine". Grow the minimum to what the styled text needs
  // (never shrink it, or the bar would jitter as numbers change).
  label->ensurePolished();
  const int needed = label->sizeHint().width();
  if (needed > label->minimumWidth()) label->setMinimumWidth(needed);
}

QString OperatorStatusBar::deviceText(const QString& name) const {
  const auto it = devices_.find(name);
  return it == devices_.end() ? QString() : it->second->text();
}

double OperatorStatusBar::deviceRateHz(const QString& name) const {
  const auto it = rates_.find(name);
  return it == rates_.end() ? 0.0 : it->second.hz;
}

QString OperatorStatusBar::rateText() const {
  return rate_->text();
}
QString OperatorStatusBar::odometryText() const {
  return odometry_->text();
}
QString OperatorStatusBar::truthText() const {
  return truth_->isHidden() ? QString() : truth_->text();
}
QString OperatorStatusBar::collisionText() const {
  return collision_->text();
}

void OperatorStatusBar::showTelemetry(const TelemetryPtr& t) {
  if (!t || (t->time - lastRefresh_ < kRefresh && t->time >= lastRefresh_)) return;
  lastRefresh_ = t->time;

  setBadge(rate_, tr("Engine %1 Hz · %2 ms").arg(t->rateHz, 0, 'f', 1).arg(t->cycleMs, 0, 'f', 1),
           t->rateHz > 0 && t->rateHz < 0.85 * nominalRateHz_ ? status::warning() : QColor());
  odometry_->setText(tr("Odometry %1").arg(poseText(t->odometry.pose)));
  if (t->groundTruth) {
    truth_->setText(tr("Sim truth %1").arg(poseText(t->groundTruth->pose)));
    truth_->show();
  } else {
    truth_->hide();
  }
  const bool collision = t->odometry.collision || (t->groundTruth && t->groundTruth->inCollision);
  if (collision)
    setBadge(collision_, tr("COLLISION"), status::fault());
  else
    setBadge(collision_, tr("no contact"), QColor());

  for (const auto& d : t->devices) {
    const QString name = QString::fromStdString(d.name);
    QLabel*& badge = devices_[name];
    if (!badge) {
      badge = new QLabel(devicesBox_);
      badge->setTextFormat(Qt::PlainText);
      devicesLayout_->addWidget(badge);
    }
    const bool ok = d.state == engine::DeviceState::Ok;
    deviceOk_[name] = ok;
    auto& w = rates_[name];
    if (w.calls == 0 && w.start == hardware::Time{0}) {
      w.start = t->time;
      w.calls = d.calls;
    } else if (t->time - w.start >= std::chrono::seconds(1)) {
      w.hz = double(d.calls - w.calls) / hardware::toSeconds(t->time - w.start);
      w.start = t->time;
      w.calls = d.calls;
    }
    const QString rate = w.hz > 0 ? QString::number(w.hz, 'f', w.hz < 10 ? 1 : 0) : "–";
    setBadge(badge, tr("%1 %2 Hz · %3 ms").arg(name, rate).arg(d.lastCallMs, 0, 'f', 1),
             ok ? status::ok() : status::fault());
    badge->setToolTip(ok ? tr("%1: ok, %2 calls/s over the last second, last call %3 ms, %4 "
                              "calls")
                               .arg(name, rate)
                               .arg(d.lastCallMs, 0, 'f', 1)
                               .arg(d.calls)
                         : tr("%1: FAULT — %2").arg(name, QString::fromStdString(d.message)));
  }
}

}  // namespace visnav::ui
