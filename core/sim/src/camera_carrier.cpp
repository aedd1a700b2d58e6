#include "visnav/sim/camera_carrier.h"

#include <cmath>

namespace visnav::sim {

std::string nonExecutableAxes(const Twist6& cmd, const Twist6& r) {
  static const char* kNames[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  const double lin = cmd.head<3>().norm(), ang = cmd.tail<3>().norm();
  std::string out;
  for (int i = 0; i < 6; ++i) {
    const double bound = 0.01 * (i < 3 ? lin : ang) + 1e-5;
    if (std::abs(r(i)) > bound) out += (out.empty() ? "" : ",") + std::string(kNames[i]);
  }
  return out;
}

CarrierStep FreeCameraCarrier::apply(const servo::CameraTwist& twist, double dt) {
  CarrierStep s;
  s.commanded = twist;
  s.executable = twist;
  body_.apply(twist.v, twist.w, dt);
  return s;
}

}  // namespace visnav::sim
