#include "visnav/navigation/obstacle_avoidance.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include "visnav/vision/perception_pipeline.h"

namespace visnav::navigation {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

ObstacleAvoidance::ObstacleAvoidance(ObstacleAvoidanceSettings settings,
                                     std::shared_ptr<const ReactiveMemory> memory)
    : settings_(settings), memory_(std::move(memory)) {}

std::string ObstacleAvoidance::name() const {
  return settings_.ignorePosts ? "obstacle avoidance (door)" : "obstacle avoidance";
}

void ObstacleAvoidance::reset() {
  lastFrame_ = 0;
  engaged_ = false;
  clearFor_ = 0;
  pathTtc_ = 0.0;
  last_ = {};
  lastTime_ = -1.0;
  avoidSide_ = 0.0;
}

BehaviourOutput ObstacleAvoidance::step(const BehaviourInput& in) {
  const auto& s = settings_;
  const auto* motion = in.perception ? in.perception->motion.get() : nullptr;
  if (!motion || !motion->omni) {
    last_ = {};
    last_.reason = "no omni perception";
    engaged_ = false;
    return last_;
  }
  if (in.perception->number == lastFrame_) return last_;
  lastFrame_ = in.perception->number;
  const auto& f = motion->ttc;
  const double pathHalf = (s.ignorePosts ? s.postFreeHalfAngleDeg : s.pathHalfAngleDeg) * kDeg;

  // The path's time to contact: per path column the median of its confident cells, then the
  // smallest over the path columns.
  pathTtc_ = 0.0;
  int pathColumn = -1;
  for (int c = 0; c < f.cols; ++c) {
    if (std::abs(f.columnDirectionRad[std::size_t(c)]) > pathHalf) continue;
    std::vector<double> ttc;
    for (int r = 0; r < f.rows; ++r)
      if (f.at(r, c).confidence >= s.minConfidence && f.at(r, c).ttc > 0.0)
        ttc.push_back(f.at(r, c).ttc);
    if (int(ttc.size()) < s.minCellsPerColumn) continue;
    const double t = median(ttc);
    if (pathColumn < 0 || t < pathTtc_) pathTtc_ = t, pathColumn = c;
  }
  const bool near = pathColumn >= 0 && pathTtc_ < s.triggerTtc;
  const bool clear = pathColumn < 0 || pathTtc_ > s.releaseTtc;
  // The course: low-pass filtered heading while passive, held while avoiding.
  if (lastTime_ < 0.0) {
    travelYaw_ = in.odometry.theta;
  } else if (!engaged_ && !near) {
    const double a = std::clamp((in.time - lastTime_) / s.courseTimeConstant, 0.0, 1.0);
    travelYaw_ =
        geometry::wrapAngle(travelYaw_ + a * geometry::wrapAngle(in.odometry.theta - travelYaw_));
  }
  lastTime_ = in.time;
  if (near) {
    engaged_ = true;
    clearFor_ = 0;
  } else if (engaged_) {
    clearFor_ = clear ? clearFor_ + 1 : 0;
    if (clearFor_ >= s.holdCycles) engaged_ = false;
  }
  if (!engaged_) avoidSide_ = 0.0;

  BehaviourOutput o;
  std::ostringstream why;
  why.precision(2);
  why << std::fixed;
  if (!engaged_) {
    if (pathColumn < 0)
      why << "path: no confident ttc";
    else
      why << "path clear, ttc " << pathTtc_ << " s";
    o.reason = why.str();
    last_ = o;
    return last_;
  }
  // Heading: eq. 3.6 fixed over the allowed columns (memory, door opening).
  auto allowed = memory_ ? memory_->allowedColumns(f, in.odometry.theta)
                         : std::vector<char>(f.excluded.begin(), f.excluded.end());
  if (!memory_)
    for (auto& a : allowed) a = !a;
  if (s.ignorePosts)
    for (int c = 0; c < f.cols; ++c)
      if (std::abs(f.columnDirectionRad[std::size_t(c)]) > pathHalf) allowed[std::size_t(c)] = 0;
  const double offset =
      s.penaliseFromCurrentHeading ? 0.0 : geometry::wrapAngle(in.odometry.theta - travelYaw_);
  // The obstacle's side is decided when the layer engages and held until it releases, so noise
  // in a later frame cannot swing the robot back toward the obstacle.
  if (avoidSide_ == 0.0)
    avoidSide_ =
        pathColumn >= 0 && f.columnDirectionRad[std::size_t(pathColumn)] < 0.0 ? -1.0 : 1.0;
  const double obstacleSide = avoidSide_;  // + = the obstacle is on the left
  for (int c = 0; c < f.cols; ++c) {
    const double dir = f.columnDirectionRad[std::size_t(c)];
    if (std::abs(dir + offset) > s.maxDeviationDeg * kDeg) allowed[std::size_t(c)] = 0;
    const bool towards = obstacleSide * dir > 0.0;
    if (s.mirrorHeading ? !towards : towards) allowed[std::size_t(c)] = 0;  // away from it
  }
  const auto column = chooseHeadingColumn(f, allowed, s.turnWeight, offset);
  // Without a usable column: back toward the travel direction.
  double heading = column ? f.columnDirectionRad[std::size_t(*column)] : -offset;
  o.active = true;
  const double ttc = pathColumn >= 0 ? pathTtc_ : s.triggerTtc;
  o.twist.v = std::clamp(s.cruiseSpeed * ttc / s.triggerTtc, s.minSpeed, s.cruiseSpeed);
  if (pathColumn >= 0 && pathTtc_ < s.stopTtc) o.twist.v = 0.0;
  o.twist.omega = std::clamp(s.turnGain * heading, -s.maxTurnRate, s.maxTurnRate);
  if (pathColumn >= 0)
    why << "obstacle ahead, ttc " << pathTtc_ << " s";
  else
    why << "avoiding";
  if (column)
    why << ", heading " << heading / kDeg << " deg (column " << *column << ")";
  else
    why << ", no usable column: back to the course";
  o.reason = why.str();
  last_ = o;
  return last_;
}

}  // namespace visnav::navigation
