#include "visnav/mission/stall_watch.h"

#include <cmath>
#include <cstdio>

namespace visnav::mission {

std::optional<std::string> StallWatch::observe(const MissionSettings& s,
                                               const navigation::ArbiterDecision* d, double time,
                                               const geometry::RobotPose& odometry) {
  const bool pushing = s.stallSeconds > 0 && d && d->winner >= 0 && d->fault.empty() &&
                       std::abs(d->output.twist.v) >= s.stallSpeed;
  if (!pushing) {
    since_.reset();
    return std::nullopt;
  }
  if (!since_ || geometry::distance(from_, odometry) > s.stallDistance) {
    since_ = time;
    from_ = odometry;
    return std::nullopt;
  }
  if (time - *since_ < s.stallSeconds) return std::nullopt;
  char buf[160];
  std::snprintf(buf, sizeof buf, " commanded %.2f m/s for %.1f s and the robot moved %.3f m",
                d->output.twist.v, time - *since_, geometry::distance(from_, odometry));
  return "stalled: " + d->layers[std::size_t(d->winner)].name + buf + " (blocked)";
}

}  // namespace visnav::mission
