#pragma once
// On-screen joystick for driving with the mouse (or a touch screen). Drag the knob: the twist
// is proportional to its displacement from the centre, within the speed limits:
//   v = -dy / R * maxV        (up = forward)
//   omega = -dx / R * maxOmega  (left = turn left, omega > 0)
// with the displacement clamped to the travel radius R. Releasing the button, or dragging off
// the widget, recentres the knob and releases the twist (dead-man).

#include <QWidget>

#include "teleop_limits.h"
#include "visnav/geometry/robot_pose.h"

namespace visnav::ui {

class JoystickWidget : public QWidget {
  Q_OBJECT
 public:
  explicit JoystickWidget(QWidget* parent = nullptr);

  /// The twist for a knob displacement (widget pixels, y down) with travel radius R.
  static geometry::Twist2D twistFor(QPointF offset, double radius, const TeleopLimits& limits);

  void setLimits(const TeleopLimits& limits);
  /// Centre of the travel circle, widget coordinates.
  QPointF centre() const;
  /// Travel radius of the knob centre, pixels.
  double radius() const;
  bool dragging() const { return dragging_; }
  geometry::Twist2D twist() const;
  /// Back to the centre; releases the twist if one was held.
  void recentre();

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;
  bool hasHeightForWidth() const override { return true; }
  int heightForWidth(int w) const override { return w; }

 signals:
  void twistHeld(visnav::geometry::Twist2D twist);
  void twistReleased();

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;

 private:
  double knobRadius() const;
  void moveKnob(QPointF pos);

  TeleopLimits limits_;
  QPointF offset_;  ///< knob displacement from the centre, clamped to radius()
  bool dragging_ = false;
};

}  // namespace visnav::ui
