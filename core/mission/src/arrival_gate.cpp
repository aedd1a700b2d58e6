#include "visnav/mission/arrival_gate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace visnav::mission {

namespace {

std::string fixed(double value, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

double degrees(double rad) {
  return rad * 180.0 / std::numbers::pi;
}

}  // namespace

void ArrivalGate::reset(const geometry::RobotPose& odometry, double length) {
  start_ = odometry;
  length_ = length;
  stillSince_.reset();
  noted_ = false;
}

void ArrivalGate::observe(const MissionSettings&, const navigation::ArbiterDecision* d,
                          double time) {
  const bool still = d && d->winner >= 0 && std::abs(d->output.twist.v) < 1e-3 &&
                     std::abs(d->output.twist.omega) < 1e-3;
  if (!still) {
    stillSince_.reset();
  } else if (!stillSince_) {
    stillSince_ = time;
  }
}

ArrivalGate::Verdict ArrivalGate::recognised(const MissionSettings& s,
                                             const navigation::ArbiterDecision* d, double time,
                                             const geometry::RobotPose& odometry,
                                             const std::optional<geometry::RobotPose>& node) {
  Verdict v;
  if (d && d->winner >= 0 && d->output.holdsEdge) return v;  // the layer ends its edge itself
  const bool waiting =
      s.arriveStillSeconds > 0.0 && stillSince_ && time - *stillSince_ >= s.arriveStillSeconds;
  // Straight-line displacement since the leg began, like the taught length it is compared
  // with: the odometer also counts centering sway and turn-arounds.
  const double travelled = std::hypot(odometry.x - start_.x, odometry.z - start_.z);
  const double needed = s.arriveMinProgress * length_;
  const double toGo = node ? std::hypot(node->x, node->z) : 0.0;
  const double near = std::max(s.arriveNearMetres, s.arriveNearShare * length_);
  const bool far =
      node ? toGo > near || std::abs(node->theta) > s.arriveNearHeading : travelled < needed;
  if (!far || waiting) {
    v.take = true;
    v.how = far ? ", the robot waiting" : "";
    return v;
  }
  if (!noted_) {
    noted_ = true;
    v.note =
        "after " + fixed(travelled, 1) + " m of " + fixed(length_, 1) + " m taught: " +
        (node ? "its taught pose " + fixed(toGo, 1) + " m and " + fixed(degrees(node->theta), 0) +
                    " deg away: not taken before " + fixed(near, 1) + " m and " +
                    fixed(degrees(s.arriveNearHeading), 0) + " deg"
              : "not taken before " + fixed(needed, 1) + " m");
  }
  return v;
}

}  // namespace visnav::mission
