#include "teleop_panel.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QVBoxLayout>
#include <cmath>
#include <numbers>

#include "visnav/hardware/devices.h"

namespace visnav::ui {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
int toTenthDeg(double rad) {
  return static_cast<int>(std::lround(rad / kDeg * 10.0));
}
double fromTenthDeg(int v) {
  return v / 10.0 * kDeg;
}
}  // namespace

TeleopPanel::TeleopPanel(QWidget* parent)
    : QWidget(parent), joystick_(new JoystickWidget(this)), goto_(new PanTiltGoto(this)) {
  auto* layout = new QHBoxLayout(this);
  const int m = fontMetrics().height() / 2;
  layout->setContentsMargins(m, m / 2, m, m / 2);
  layout->setSpacing(m * 2);
  layout->addWidget(joystick_, 0);
  layout->addWidget(buildSpeedBox(), 0);
  layout->addWidget(buildPanTiltBox(), 1);
  joystick_->setLimits(limits());
}

QWidget* TeleopPanel::buildSpeedBox() {
  auto* box = new QGroupBox(tr("Base"), this);
  auto* form = new QFormLayout(box);
  maxV_ = new QDoubleSpinBox(box);
  maxV_->setRange(0.05, TeleopLimits::kMaxV);
  maxV_->setSingleStep(0.05);
  maxV_->setDecimals(2);
  maxV_->setSuffix(tr(" m/s"));
  maxV_->setToolTip(tr("Speed of full joystick deflection and of the driving keys"));
  maxOmega_ = new QDoubleSpinBox(box);
  maxOmega_->setRange(5.0, TeleopLimits::kMaxOmega / kDeg);
  maxOmega_->setSingleStep(5.0);
  maxOmega_->setDecimals(0);
  maxOmega_->setSuffix(tr(" °/s"));
  maxOmega_->setToolTip(tr("Turn rate of full joystick deflection and of the turning keys"));
  const TeleopLimits defaults;
  maxV_->setValue(defaults.maxV);
  maxOmega_->setValue(defaults.maxOmega / kDeg);
  commanded_ = new QLabel(box);
  commanded_->setTextFormat(Qt::PlainText);
  commanded_->setMinimumWidth(fontMetrics().horizontalAdvance("v -0.00 m/s  ω -000 °/s"));
  teleopState_ = new QLabel(box);
  teleopState_->setTextFormat(Qt::PlainText);
  form->addRow(tr("v max"), maxV_);
  form->addRow(tr("ω max"), maxOmega_);
  form->addRow(tr("Commanded"), commanded_);
  form->addRow(tr("Teleop"), teleopState_);
  gamepad_ = new QLabel(tr("none connected"), box);
  gamepad_->setObjectName("gamepadState");
  gamepad_->setTextFormat(Qt::PlainText);
  gamepad_->setWordWrap(true);
  gamepad_->setToolTip(
      tr("Hold LB (dead-man) and use the left stick to drive, the right stick "
         "for pan-tilt; RB for full speed; B latches the emergency stop."));
  form->addRow(tr("Gamepad"), gamepad_);
  auto changed = [this] { emitLimits(); };
  connect(maxV_, &QDoubleSpinBox::valueChanged, this, changed);
  connect(maxOmega_, &QDoubleSpinBox::valueChanged, this, changed);
  // Give the keyboard back to driving once a value is entered.
  for (auto* spin : {maxV_, maxOmega_})
    connect(spin, &QDoubleSpinBox::editingFinished, this, [spin] {
      if (spin->hasFocus()) spin->window()->setFocus();
    });
  return box;
}

QWidget* TeleopPanel::buildPanTiltBox() {
  auto* box = new QGroupBox(tr("Pan-tilt head"), this);
  auto* form = new QFormLayout(box);
  const hardware::PanTiltLimits lim;
  auto makeSlider = [&](double lo, double hi, QLabel*& value) {
    auto* s = new QSlider(Qt::Horizontal, box);
    s->setRange(toTenthDeg(lo), toTenthDeg(hi));
    s->setPageStep(100);
    s->setTickPosition(QSlider::TicksBelow);
    s->setTickInterval(300);
    s->setMinimumWidth(fontMetrics().height() * 10);
    value = new QLabel(box);
    value->setTextFormat(Qt::PlainText);
    value->setMinimumWidth(fontMetrics().horizontalAdvance("-000.0° → -000.0°"));
    auto* row = new QWidget(box);
    auto* h = new QHBoxLayout(row);
    h->setContentsMargins(0, 0, 0, 0);
    h->addWidget(s, 1);
    h->addWidget(value);
    return std::pair{s, row};
  };
  auto [pan, panRow] = makeSlider(lim.minPan, lim.maxPan, panValue_);
  auto [tilt, tiltRow] = makeSlider(lim.minTilt, lim.maxTilt, tiltValue_);
  pan_ = pan;
  tilt_ = tilt;
  // Slider to the right = pan right (negative pan, docs/frames.md), so invert its appearance.
  pan_->setInvertedAppearance(true);
  pan_->setToolTip(tr("Drag to turn the camera (J / L keys: pan left / right)"));
  tilt_->setToolTip(tr("Drag to tilt the camera (I / K keys: tilt up / down)"));
  form->addRow(tr("Pan"), panRow);
  form->addRow(tr("Tilt"), tiltRow);
  auto* hint = new QLabel(tr("Keys: arrows / WASD drive · J L pan · I K tilt · Space STOP"), box);
  hint->setForegroundRole(QPalette::PlaceholderText);
  hint->setWordWrap(true);
  form->addRow(hint);
  connect(pan_, &QSlider::sliderMoved, this,
          [this](int v) { goto_->setPanTarget(fromTenthDeg(v)); });
  connect(tilt_, &QSlider::sliderMoved, this,
          [this](int v) { goto_->setTiltTarget(fromTenthDeg(v)); });
  connect(pan_, &QSlider::actionTriggered, this, [this](int action) {
    if (action != QAbstractSlider::SliderMove && action != QAbstractSlider::SliderNoAction)
      goto_->setPanTarget(fromTenthDeg(pan_->sliderPosition()));  // page steps, clicks
  });
  connect(tilt_, &QSlider::actionTriggered, this, [this](int action) {
    if (action != QAbstractSlider::SliderMove && action != QAbstractSlider::SliderNoAction)
      goto_->setTiltTarget(fromTenthDeg(tilt_->sliderPosition()));
  });
  return box;
}

TeleopLimits TeleopPanel::limits() const {
  TeleopLimits l;
  l.maxV = maxV_->value();
  l.maxOmega = maxOmega_->value() * kDeg;
  return l;
}

void TeleopPanel::setLimits(const TeleopLimits& limits) {
  maxV_->setValue(limits.maxV);
  maxOmega_->setValue(limits.maxOmega / kDeg);
}

void TeleopPanel::emitLimits() {
  joystick_->setLimits(limits());
  emit limitsChanged(limits());
}

void TeleopPanel::showGamepad(const hardware::GamepadCommand& c, const QString& name) {
  if (!c.connected)
    gamepad_->setText(tr("none connected"));
  else if (c.emergencyStop)
    gamepad_->setText(tr("%1: e-stop pressed").arg(name));
  else if (c.deadMan)
    gamepad_->setText(tr("%1: driving, v %2 m/s  ω %3 °/s")
                          .arg(name)
                          .arg(c.twist.v, 0, 'f', 2)
                          .arg(c.twist.omega / kDeg, 0, 'f', 0));
  else
    gamepad_->setText(tr("%1: hold LB to drive").arg(name));
}

void TeleopPanel::showTelemetry(const TelemetryPtr& t) {
  if (!t) return;
  commanded_->setText(tr("v %1 m/s  ω %2 °/s")
                          .arg(t->commandedTwist.v, 0, 'f', 2)
                          .arg(t->commandedTwist.omega / kDeg, 0, 'f', 0));
  teleopState_->setText(t->emergencyStop  ? tr("stopped (e-stop)")
                        : t->safeStop     ? tr("stopped (fault)")
                        : t->teleopActive ? tr("driving")
                                          : tr("idle"));
  goto_->update(t->panTilt);
  const auto follow = [](QSlider* s, QLabel* value, double measured, bool moving) {
    if (!s->isSliderDown() && !moving) {
      const QSignalBlocker block(s);
      s->setValue(toTenthDeg(measured));
    }
    if (moving)
      value->setText(QStringLiteral("%1° → %2°")
                         .arg(measured / kDeg, 0, 'f', 1)
                         .arg(s->value() / 10.0, 0, 'f', 1));
    else
      value->setText(QStringLiteral("%1°").arg(measured / kDeg, 0, 'f', 1));
  };
  follow(pan_, panValue_, t->panTilt.pan, goto_->active() || pan_->isSliderDown());
  follow(tilt_, tiltValue_, t->panTilt.tilt, goto_->active() || tilt_->isSliderDown());
}

}  // namespace visnav::ui
