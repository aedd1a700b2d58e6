#include "joystick_widget.h"

#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace visnav::ui {

JoystickWidget::JoystickWidget(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Preferred);
  setToolTip(
      tr("Drag the knob to drive: up = forward, left = turn left.\n"
         "Release to stop."));
  setFocusPolicy(Qt::NoFocus);
}

geometry::Twist2D JoystickWidget::twistFor(QPointF offset, double radius,
                                           const TeleopLimits& limits) {
  if (radius <= 0) return {};
  const double len = std::hypot(offset.x(), offset.y());
  if (len > radius) offset *= radius / len;
  return {-offset.y() / radius * limits.maxV, -offset.x() / radius * limits.maxOmega};
}

void JoystickWidget::setLimits(const TeleopLimits& limits) {
  limits_ = limits;
  if (dragging_) emit twistHeld(twist());
}

QPointF JoystickWidget::centre() const {
  return QRectF(rect()).center();
}

double JoystickWidget::knobRadius() const {
  return std::max(6.0, 0.14 * std::min(width(), height()));
}

double JoystickWidget::radius() const {
  return std::max(1.0, 0.5 * std::min(width(), height()) - knobRadius() - 2.0);
}

geometry::Twist2D JoystickWidget::twist() const {
  return dragging_ ? twistFor(offset_, radius(), limits_) : geometry::Twist2D{};
}

QSize JoystickWidget::sizeHint() const {
  const int s = fontMetrics().height() * 10;
  return {s, s};
}

QSize JoystickWidget::minimumSizeHint() const {
  const int s = fontMetrics().height() * 6;
  return {s, s};
}

void JoystickWidget::recentre() {
  const bool was = dragging_;
  dragging_ = false;
  offset_ = {};
  update();
  if (was) emit twistReleased();
}

void JoystickWidget::moveKnob(QPointF pos) {
  QPointF d = pos - centre();
  const double len = std::hypot(d.x(), d.y());
  if (len > radius()) d *= radius() / len;
  offset_ = d;
  update();
  emit twistHeld(twist());
}

void JoystickWidget::mousePressEvent(QMouseEvent* e) {
  if (e->button() != Qt::LeftButton) return;
  const QPointF d = e->position() - centre();
  if (std::hypot(d.x(), d.y()) > radius() + knobRadius()) return;  // outside the pad
  dragging_ = true;
  moveKnob(e->position());
}

void JoystickWidget::mouseMoveEvent(QMouseEvent* e) {
  if (!dragging_) return;
  if (!rect().contains(e->position().toPoint())) {  // dragged off the widget: dead-man
    recentre();
    return;
  }
  moveKnob(e->position());
}

void JoystickWidget::mouseReleaseEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton) recentre();
}

void JoystickWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const QPalette& pal = palette();
  const QPointF c = centre();
  const double r = radius(), k = knobRadius();

  p.setPen(QPen(pal.color(QPalette::Mid), 1.5));
  p.setBrush(pal.color(QPalette::Base));
  p.drawEllipse(c, r + k, r + k);
  p.setPen(QPen(pal.color(QPalette::Mid), 1, Qt::DashLine));
  p.drawLine(QPointF(c.x() - r, c.y()), QPointF(c.x() + r, c.y()));
  p.drawLine(QPointF(c.x(), c.y() - r), QPointF(c.x(), c.y() + r));
  p.drawEllipse(c, 0.5 * r, 0.5 * r);

  // Direction hints in the palette's text colour.
  p.setPen(pal.color(QPalette::PlaceholderText));
  const QFontMetricsF fm(font());
  auto label = [&](const QString& s, QPointF at) {
    const QRectF b = fm.boundingRect(s);
    p.drawText(QPointF(at.x() - b.width() / 2, at.y() + fm.ascent() / 2 - 1), s);
  };
  label(tr("fwd"), {c.x(), c.y() - r - k / 2 + fm.height() / 2});
  label(tr("rev"), {c.x(), c.y() + r + k / 2 - fm.height() / 2});

  p.setPen(QPen(pal.color(QPalette::Shadow), 1));
  p.setBrush(dragging_ ? pal.color(QPalette::Highlight) : pal.color(QPalette::Button));
  p.drawEllipse(c + offset_, k, k);
}

}  // namespace visnav::ui
