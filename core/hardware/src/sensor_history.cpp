#include "visnav/hardware/sensor_history.h"

#include <algorithm>

namespace visnav::hardware {
namespace {

double lerp(double a, double b, double s) {
  return a + (b - a) * s;
}

Time lerp(Time a, Time b, double s) {
  return a + std::chrono::duration_cast<Duration>((b - a) * s);
}

template <class Sample>
void push(std::deque<Sample>& q, const Sample& x, Duration span) {
  if (!q.empty() && x.stamp <= q.back().stamp) return;
  q.push_back(x);
  while (q.size() > 2 && q.back().stamp - q.front().stamp > span) q.pop_front();
}

template <class Sample>
std::optional<Sample> sampleAt(const std::deque<Sample>& q, Time t, Duration maxHold) {
  if (q.empty() || t < q.front().stamp) return std::nullopt;
  if (t >= q.back().stamp) {
    if (t - q.back().stamp > maxHold) return std::nullopt;
    Sample last = q.back();  // held, not extrapolated: a stale sample says nothing about motion
    return last;
  }
  const auto after =
      std::upper_bound(q.begin(), q.end(), t, [](Time x, const Sample& s) { return x < s.stamp; });
  const auto before = after - 1;
  const double s = toSeconds(t - before->stamp) / toSeconds(after->stamp - before->stamp);
  auto out = interpolate(*before, *after, s);
  out.stamp = t;
  return out;
}

}  // namespace

Odometry interpolate(const Odometry& a, const Odometry& b, double s) {
  Odometry o;
  o.stamp = lerp(a.stamp, b.stamp, s);
  o.pose.x = lerp(a.pose.x, b.pose.x, s);
  o.pose.z = lerp(a.pose.z, b.pose.z, s);
  o.pose.theta =
      geometry::wrapAngle(a.pose.theta + geometry::wrapAngle(b.pose.theta - a.pose.theta) * s);
  o.twist.v = lerp(a.twist.v, b.twist.v, s);
  o.twist.omega = lerp(a.twist.omega, b.twist.omega, s);
  o.collision = s < 0.5 ? a.collision : b.collision;
  return o;
}

PanTiltState interpolate(const PanTiltState& a, const PanTiltState& b, double s) {
  return {lerp(a.stamp, b.stamp, s), lerp(a.pan, b.pan, s), lerp(a.tilt, b.tilt, s)};
}

SensorHistory::SensorHistory(Duration span) : span_(span) {}

void SensorHistory::add(const Odometry& odometry) {
  push(odometry_, odometry, span_);
}
void SensorHistory::add(const PanTiltState& panTilt) {
  push(panTilt_, panTilt, span_);
}

void SensorHistory::clear() {
  odometry_.clear();
  panTilt_.clear();
}

std::optional<Odometry> SensorHistory::odometryAt(Time t, Duration maxHold) const {
  return sampleAt(odometry_, t, maxHold);
}

std::optional<PanTiltState> SensorHistory::panTiltAt(Time t, Duration maxHold) const {
  return sampleAt(panTilt_, t, maxHold);
}

}  // namespace visnav::hardware
