#include "visnav/navigation/homing_polar_controller.h"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "visnav/geometry/robot_pose.h"

namespace visnav::navigation {

std::vector<std::string> PolarHomingController::errorNames() const {
  return {"lateral", "longitudinal", "heading_rad", "rho", "alpha_rad"};
}

HomingCommand PolarHomingController::step(const HomingStepInput& in) {
  HomingCommand c;
  last_ = planarHomingErrors(in.pairs, in.plane, s_.errors);  // steps 1-2
  if (!last_.valid) {
    conv_.reset();
    c.reason = "polar: " + last_.reason;
    return c;
  }
  c.valid = true;
  const double rho = std::hypot(last_.lateral, last_.longitudinal);  // eq. 4.24 (adapted)
  double alpha = last_.bearing;                                      // eq. 4.23
  double direction = 1.0;
  if (s_.allowReverse && std::abs(alpha) > std::numbers::pi / 2) {
    direction = -1.0;
    alpha = geometry::wrapAngle(alpha - std::numbers::pi);
  }
  c.errors = {last_.lateral, last_.longitudinal, last_.heading, rho, alpha};
  char buf[200];
  if (conv_.update(last_)) {
    c.converged = true;
    std::snprintf(buf, sizeof buf, "polar: converged (rho %.3f, heading %.2f deg)", rho,
                  last_.heading * 180.0 / std::numbers::pi);
    c.reason = buf;
    return c;
  }
  if (rho < s_.rhoAlign) aligning_ = true;
  if (rho > 2.0 * s_.rhoAlign) aligning_ = false;
  if (aligning_) {
    c.twist = saturate({-s_.k1 * last_.longitudinal, s_.kAlign * last_.heading}, s_.limits);
    std::snprintf(buf, sizeof buf, "polar: final alignment, rho %.3f, heading %.2f deg", rho,
                  last_.heading * 180.0 / std::numbers::pi);
    c.reason = buf;
    return c;
  }
  // eq. 4.25; the heading term turns the robot so that it arrives along the goal heading.
  const geometry::Twist2D raw{direction * s_.k1 * rho, s_.k2 * last_.heading + s_.k3 * alpha};
  c.twist = saturate(raw, s_.limits);  // eq. 4.15
  std::snprintf(buf, sizeof buf, "polar: rho %.3f, alpha %.1f deg, heading %.1f deg%s", rho,
                alpha * 180.0 / std::numbers::pi, last_.heading * 180.0 / std::numbers::pi,
                direction < 0 ? ", reversing" : "");
  c.reason = buf;
  return c;
}

}  // namespace visnav::navigation
