#include "door_opening_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "visnav/vision/perception_pipeline.h"

namespace visnav::navigation {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

void DoorOpeningCheck::add(const vision::PerceptionFrame& frame, double leftBearing,
                           double rightBearing, double doorDistance, double speed, double turnRate,
                           double cameraHeight, double lintelHeight) {
  const bool steady = lastSpeed_ >= 0.0 && std::abs(speed - lastSpeed_) <= s_.steadySpeedChange &&
                      std::abs(turnRate) <= s_.maxTurnRate;
  lastSpeed_ = speed;
  if (!steady) return;
  if (!frame.motion || !frame.motion->omni || speed < s_.minSpeed || doorDistance <= 0.05) return;
  const auto& flow = frame.motion->frontalFlow;
  const auto& k = frame.motion->frontalK;
  ++frames_;
  if (flow.dt <= 0.0) return;
  // Rows of the door's sill (floor at the door plane) and lintel in the frontal view (level).
  const double vSill = k.cy + k.fy * cameraHeight / doorDistance;
  const double vLintel = k.cy - k.fy * (lintelHeight - cameraHeight) / doorDistance;
  std::vector<double> depth;
  for (const auto& f : flow.vectors) {
    const double u = 0.5 * (f.from.x + f.to.x), v = 0.5 * (f.from.y + f.to.y);
    const double azimuth = std::atan2(k.cx - u, k.fx);  // + left
    if (azimuth > leftBearing || azimuth < rightBearing || v > vSill || v < vLintel) continue;
    // Pure forward translation along the optical axis (rotation purged): the focus of expansion
    // is the principal point and a point at depth Z moves radially with dr/dt = r v / Z.
    const double r0 = std::hypot(f.from.x - k.cx, f.from.y - k.cy);
    const double r1 = std::hypot(f.to.x - k.cx, f.to.y - k.cy);
    if (0.5 * (r0 + r1) < 6.0) continue;  // too close to the focus of expansion
    const double dr = r1 - r0;
    const double z = dr > 1e-3 ? 0.5 * (r0 + r1) * speed * flow.dt / dr : 50.0;
    depth.push_back(std::min(z, 50.0));
  }
  if (int(depth.size()) < s_.minVectorsPerFrame) return;
  ++texturedFrames_;
  beyond_.push_back(median(depth) - doorDistance);
}

DoorOpeningVerdict DoorOpeningCheck::verdict() const {
  if (texturedFrames_ >= s_.minFrames || frames_ >= s_.maxFrames) return decideNow();
  return DoorOpeningVerdict::Undecided;
}

DoorOpeningVerdict DoorOpeningCheck::decideNow() const {
  if (texturedFrames_ < std::max(3, s_.minFrames / 2)) return DoorOpeningVerdict::Closed;
  return median(beyond_) > s_.openBeyond ? DoorOpeningVerdict::Open : DoorOpeningVerdict::Closed;
}

std::string DoorOpeningCheck::explain() const {
  char buf[200];
  if (texturedFrames_ < std::max(3, s_.minFrames / 2)) {
    std::snprintf(buf, sizeof buf,
                  "homogeneous opening: texture in %d of %d frames (no depth seen through it)",
                  texturedFrames_, frames_);
  } else {
    std::snprintf(buf, sizeof buf,
                  "median depth %.2f m beyond the door plane over %d textured of %d frames",
                  median(beyond_), texturedFrames_, frames_);
  }
  return buf;
}

}  // namespace visnav::navigation
