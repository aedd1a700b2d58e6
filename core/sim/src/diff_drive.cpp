#include "visnav/sim/diff_drive.h"

#include <algorithm>
#include <cmath>

namespace visnav::sim {

using geometry::RobotPose;
using geometry::Twist2D;

Twist2D DiffDriveModel::limitedTwist(const Twist2D& cmd, double dt) const {
  const double half = 0.5 * limits_.wheelBase;
  // Wheel speeds of the command; omega > 0 turns left, so the right wheel runs faster.
  double left = cmd.v - cmd.omega * half;
  double right = cmd.v + cmd.omega * half;
  const double peak = std::max(std::abs(left), std::abs(right));
  if (peak > limits_.maxWheelSpeed) {
    const double s = limits_.maxWheelSpeed / peak;  // keeps the curvature
    left *= s;
    right *= s;
  }
  const double curLeft = twist_.v - twist_.omega * half;
  const double curRight = twist_.v + twist_.omega * half;
  const double step = limits_.maxWheelAccel * dt;
  left = std::clamp(left, curLeft - step, curLeft + step);
  right = std::clamp(right, curRight - step, curRight + step);
  return {0.5 * (left + right), (right - left) / limits_.wheelBase};
}

Twist2D DiffDriveModel::update(const Twist2D& cmd, double dt) {
  twist_ = limitedTwist(cmd, dt);
  return twist_;
}

// eq. 2.25 integrated exactly along the arc of a constant twist.
RobotPose DiffDriveModel::integrate(const RobotPose& p, const Twist2D& t, double dt) {
  RobotPose out = p;
  const double th1 = p.theta + t.omega * dt;
  if (std::abs(t.omega) < 1e-9) {
    out.x += t.v * dt * std::sin(p.theta);
    out.z += t.v * dt * std::cos(p.theta);
  } else {
    const double r = t.v / t.omega;
    out.x += r * (std::cos(p.theta) - std::cos(th1));
    out.z += r * (std::sin(th1) - std::sin(p.theta));
  }
  out.theta = geometry::wrapAngle(th1);
  return out;
}

}  // namespace visnav::sim
