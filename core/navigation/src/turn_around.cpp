#include "visnav/navigation/turn_around.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "visnav/vision/perception_pipeline.h"

namespace visnav::navigation {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

TurnAround::TurnAround(TurnAroundSettings settings, std::shared_ptr<ReactiveMemory> memory)
    : settings_(settings),
      memory_(memory ? std::move(memory) : std::make_shared<ReactiveMemory>()) {}

void TurnAround::reset() {
  memory_->reset();
  lastFrame_ = 0;
  suspect_ = settle_ = turns_ = 0;
  turning_ = false;
  cause_.clear();
  passive_ = {};
}

BehaviourOutput TurnAround::step(const BehaviourInput& in) {
  const auto& s = settings_;
  const double yaw = in.odometry.theta;
  if (turning_) {  // closed on odometry, whatever the perception says
    turned_ += direction_ * geometry::wrapAngle(yaw - lastYaw_);
    lastYaw_ = yaw;
    const double left = std::numbers::pi - turned_;
    if (left <= s.turnToleranceDeg * kDeg) {
      turning_ = false;
      settle_ = s.settleCycles;
      suspect_ = 0;
    } else {
      BehaviourOutput o;
      o.active = true;
      o.twist = {0.0, direction_ * s.turnRate};
      std::ostringstream why;
      why.precision(0);
      why << std::fixed << cause_ << ": turning, " << std::abs(left) / kDeg << " deg to go";
      o.reason = why.str();
      return o;
    }
  }
  const auto* motion = in.perception ? in.perception->motion.get() : nullptr;
  if (!motion || !motion->omni) {
    passive_ = {};
    passive_.reason = "no omni perception";
    return passive_;
  }
  if (in.perception->number == lastFrame_) return passive_;
  lastFrame_ = in.perception->number;
  const auto& f = motion->ttc;
  memory_->update(f, yaw);

  BehaviourOutput o;
  if (settle_ > 0) {
    --settle_;
    o.reason = "settling after the turn";
    passive_ = o;
    return passive_;
  }
  // The two situations of sec. 3.3.2-3.3.3, judged only while the robot translates.
  const bool moving = std::abs(in.velocity.v) >= s.minMeasuredSpeed && motion->frontalFlow.dt > 0;
  int confident = 0, near = 0;
  for (int c = 0; c < f.cols; ++c) {
    const auto j = std::size_t(c);
    if (f.columnConfidence[j] < s.minConfidence) continue;
    ++confident;
    near += f.columnTtc[j] < s.deadEndTtc;
  }
  int vectors = 0;  // flow vectors ahead (their start column's direction)
  const auto& k = motion->frontalK;
  for (const auto& v : motion->frontalFlow.vectors)
    vectors +=
        k.fx > 0 && std::abs(std::atan((k.cx - v.from.x) / k.fx)) <= s.aheadHalfAngleDeg * kDeg;
  const bool textureless = vectors < s.texturelessVectors;
  const bool deadEnd = !textureless && confident >= s.deadEndColumns && near == confident;
  std::string cause =
      textureless ? "textureless field fills the view" : (deadEnd ? "dead end" : "");
  suspect_ = (moving && !cause.empty()) ? suspect_ + 1 : 0;
  std::ostringstream why;
  if (memory_->sideWallLeft() || memory_->sideWallRight())
    why << "side wall remembered" << (memory_->sideWallLeft() ? " left" : "")
        << (memory_->sideWallRight() ? " right" : "") << "; ";
  if (suspect_ >= s.confirmCycles && !s.disabled) {
    if (textureless) memory_->rememberTexturelessPlane(yaw, s.viewHalfWidthDeg * kDeg);
    turning_ = true;
    ++turns_;
    direction_ = f.rightGain > f.leftGain ? -1.0 : 1.0;
    turned_ = 0.0;
    lastYaw_ = yaw;
    cause_ = cause;
    suspect_ = 0;
    o.active = true;
    o.twist = {0.0, direction_ * s.turnRate};
    o.reason = why.str() + cause + ": turning 180 deg";
    passive_ = {};
    passive_.reason = o.reason;
    return o;
  }
  why << (cause.empty() ? std::string("passage ahead")
                        : cause + " (" + std::to_string(suspect_) + "/" +
                              std::to_string(s.confirmCycles) + ")");
  o.reason = why.str();
  passive_ = o;
  return passive_;
}

}  // namespace visnav::navigation
