#include "visnav/navigation/homing_moments_controller.h"

#include <cmath>
#include <cstdio>

namespace visnav::navigation {

namespace {

double gate(double r) {
  return r / (1.0 + r);
}

std::string format(const char* fmt, double a, double b, double c) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

}  // namespace

MomentsBehaviours momentsBehaviours(const PlanarHomingErrors& e, const MomentsHomingSettings& s) {
  const double y = -e.lateral, l = e.longitudinal, psi = -e.heading, dth = e.heading;
  const double travel = l > 0 ? -1.0 : 1.0;  // towards the goal along its heading (-sign f_z)
  MomentsBehaviours b;
  if (s.regularised) {
    b.v1 = -s.k1 * l * gate(std::abs(l) / (std::abs(y * psi) + s.eps));       // eq. 4.19
    b.w2 = s.k2 * dth * gate(std::abs(dth) / (y * y + s.eps));                // eq. 4.20
    b.v3 = -s.k3 * y * std::sin(psi) / (1.0 + l * l / s.eps);                 // eq. 4.21
    b.w4 = -travel * s.k4 * y * gate(std::abs(y) / (std::abs(psi) + s.eps));  // eq. 4.22
  } else {
    // The literal table 4.2 (signs as above): divides by products of the errors.
    b.v1 = -s.k1 * l * std::abs(l / (y * psi));
    b.w2 = s.k2 * dth * std::abs(dth / (y * y));
    b.v3 = -s.k3 * y * std::sin(psi) / (l * l);
    b.w4 = -travel * s.k4 * (y / psi) * std::abs(y / psi);
  }
  return b;
}

std::vector<std::string> MomentsHomingController::errorNames() const {
  return {"lateral", "longitudinal", "heading_rad"};
}

HomingCommand MomentsHomingController::step(const HomingStepInput& in) {
  HomingCommand c;
  last_ = planarHomingErrors(in.pairs, in.plane, s_.errors);
  if (!last_.valid) {
    conv_.reset();
    c.reason = "moments: " + last_.reason;
    return c;
  }
  c.valid = true;
  c.errors = {last_.lateral, last_.longitudinal, last_.heading};
  if (conv_.update(last_)) {
    c.converged = true;
    c.reason = format("moments: converged (lateral %.3f, longitudinal %.3f, heading %.2f deg)",
                      last_.lateral, last_.longitudinal, last_.heading * 180.0 / M_PI);
    return c;
  }
  const auto b = momentsBehaviours(last_, s_);
  // Step 6, motor command fusion: B1 and B3 drive both wheels alike, B2 and B4 oppositely.
  const geometry::Twist2D raw{b.v1 + b.v3, b.w2 + b.w4};
  c.twist = saturate(raw, s_.limits);  // eq. 4.15
  const double parts[4] = {std::abs(b.v1), std::abs(b.w2), std::abs(b.v3), std::abs(b.w4)};
  int dominant = 0;
  for (int i = 1; i < 4; ++i)
    if (parts[i] > parts[dominant]) dominant = i;
  static const char* names[4] = {"B1 longitudinal", "B2 orientation", "B3 lateral",
                                 "B4 lateral turn"};
  c.reason = std::string("moments: ") + names[dominant] +
             format(" (lateral %.3f, longitudinal %.3f, heading %.2f deg)", last_.lateral,
                    last_.longitudinal, last_.heading * 180.0 / M_PI);
  if (!std::isfinite(raw.v) || !std::isfinite(raw.omega)) {
    c.reason += "; non-finite behaviour output stopped by eq. 4.15";
  }
  return c;
}

}  // namespace visnav::navigation
