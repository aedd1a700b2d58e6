#include "visnav/navigation/corridor_centering.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "visnav/vision/omni_perspective_view.h"
#include "visnav/vision/perception_pipeline.h"

namespace visnav::navigation {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Fit eta = A + B cot(phi) over one peripheral view's flow. `viewAzimuth` is the view's
/// direction (+ = left); a pixel's azimuth is viewAzimuth - atan((u - cx) / fx) (elevation 0).
WallEstimate fitWall(const vision::FlowField& flow, const geometry::CameraIntrinsics& k,
                     double viewAzimuth, const CorridorCenteringSettings& s) {
  WallEstimate w;
  if (flow.dt <= 0.0 || k.fx <= 0.0) return w;
  const double lo = s.minBearingDeg * kDeg, hi = s.maxBearingDeg * kDeg;
  double n = 0, sc = 0, se = 0, scc = 0, sce = 0;
  for (const auto& f : flow.vectors) {
    const double a0 = std::abs(viewAzimuth - std::atan((f.from.x - k.cx) / k.fx));
    const double a1 = std::abs(viewAzimuth - std::atan((f.to.x - k.cx) / k.fx));
    const double phi = 0.5 * (a0 + a1);
    if (phi < lo || phi > hi) continue;
    const double sinPhi = std::sin(phi);
    const double eta = (a1 - a0) / flow.dt / (sinPhi * sinPhi);  // bearing-normalised nearness
    const double c = std::cos(phi) / sinPhi;
    n += 1, sc += c, se += eta, scc += c * c, sce += c * eta;
  }
  w.vectors = int(n);
  if (w.vectors < s.minVectors) return w;
  // Least squares with a small ridge on B: a narrow spread of bearings gives B ~ 0, A ~ mean.
  const double ridge = 0.05 * n;
  const double det = n * (scc + ridge) - sc * sc;
  if (std::abs(det) < 1e-12) return w;
  const double a = ((scc + ridge) * se - sc * sce) / det;
  const double b = (n * sce - sc * se) / det;
  if (!std::isfinite(a) || !std::isfinite(b) || a <= 0.0) return w;
  w.valid = true;
  w.nearness = a;
  w.headingRad = std::atan(b / a);
  return w;
}

std::string describe(const char* side, const WallEstimate& w, int age) {
  std::ostringstream o;
  o.precision(2);
  if (!w.valid) return std::string("no flow ") + side;
  o << side << " " << std::fixed << w.nearness << "/s " << std::setprecision(0)
    << w.headingRad * 180.0 / std::numbers::pi << " deg" << (age > 0 ? " (held)" : "");
  return o.str();
}

}  // namespace

CorridorCentering::CorridorCentering(CorridorCenteringSettings settings) : settings_(settings) {}

void CorridorCentering::reset() {
  lastFrame_ = 0;
  left_ = right_ = {};
  leftAge_ = rightAge_ = 0;
  balancing_ = false;
  last_ = {};
}

BehaviourOutput CorridorCentering::step(const BehaviourInput& in) {
  const auto& s = settings_;
  const auto* motion = in.perception ? in.perception->motion.get() : nullptr;
  if (!motion || !motion->omni) {
    BehaviourOutput o;
    o.reason = "no omni perception";
    return o;
  }
  if (in.perception->number != lastFrame_) {
    lastFrame_ = in.perception->number;
    const bool moving = std::abs(in.velocity.v) >= s.minMeasuredSpeed;
    auto l = fitWall(motion->leftFlow, motion->leftK,
                     vision::leftPeripheralViewSpec().azimuthDeg * kDeg, s);
    auto r = fitWall(motion->rightFlow, motion->rightK,
                     vision::rightPeripheralViewSpec().azimuthDeg * kDeg, s);
    auto hold = [&](WallEstimate& keep, int& age, const WallEstimate& now) {
      if (moving && now.valid) {
        keep = now, age = 0;
      } else if (keep.valid && ++age > s.holdCycles) {
        keep = {}, age = 0;
      }
    };
    hold(left_, leftAge_, l);
    hold(right_, rightAge_, r);
    BehaviourOutput o;
    o.active = true;
    o.twist.v = s.speed;
    double omega = 0.0;
    const bool agree = std::abs(left_.headingRad + right_.headingRad) <= s.maxSideDisagreement;
    balancing_ = left_.valid && right_.valid && agree;
    if (balancing_) {
      // eq. 3.1 on the bearing-normalised nearness (over the measured speed: 1/d), damped by the
      // fitted heading. psi_left > 0 = towards the left wall; psi_right > 0 = towards the right.
      const double v = std::max(std::abs(in.velocity.v), s.minMeasuredSpeed);
      const double balance = (left_.nearness - right_.nearness) / v;    // 1/m
      const double psi = 0.5 * (left_.headingRad - right_.headingRad);  // + = towards left
      omega = -(s.lateralGain * s.speed * balance + s.headingGain * psi);
      if (s.flipSign) omega = -omega;
      o.reason = "balancing " + describe("left", left_, leftAge_) + ", " +
                 describe("right", right_, rightAge_);
    } else {
      o.reason = std::string(left_.valid && right_.valid ? "straight on, the sides disagree: "
                                                         : "straight on: ") +
                 describe("left", left_, leftAge_) + ", " + describe("right", right_, rightAge_);
    }
    o.twist.omega = std::clamp(omega, -s.maxTurnRate, s.maxTurnRate);
    last_ = o;
  }
  return last_;
}

}  // namespace visnav::navigation
