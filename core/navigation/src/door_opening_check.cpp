#include "visnav/navigation/door_opening_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <opencv2/core.hpp>

#include "visnav/vision/optical_flow.h"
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
                           const geometry::RobotPose& odometry, double cameraHeight,
                           double lintelHeight) {
  const bool steady = lastSpeed_ >= 0.0 && std::abs(speed - lastSpeed_) <= s_.steadySpeedChange &&
                      std::abs(turnRate) <= s_.maxTurnRate;
  lastSpeed_ = speed;
  const bool usable = steady && frame.motion && frame.motion->omni &&
                      !frame.motion->frontal.empty() && speed >= s_.minSpeed && doorDistance > 0.05;
  if (!usable) {
    anchors_.clear();
    return;
  }
  ++frames_;
  const auto& m = *frame.motion;
  // The newest anchor at least a baseline behind: this view is measured against it, and it and
  // the anchors before it are done (a sliding window: one measurement per frame).
  const double baseline = std::min(s_.baseline, s_.baselineShare * doorDistance);
  const auto far = [&](const Anchor& a) {
    return std::hypot(odometry.x - a.odometry.x, odometry.z - a.odometry.z) >= baseline;
  };
  auto newestFar = std::find_if(anchors_.rbegin(), anchors_.rend(), far);
  if (newestFar != anchors_.rend()) {
    measure(*newestFar, m.frontal, odometry);
    anchors_.erase(anchors_.begin(), newestFar.base());
  }
  // A new anchor: this view, and its opening between the posts and between sill and lintel.
  Anchor a{m.frontal, m.frontalK, odometry, doorDistance, {}};
  const auto& k = m.frontalK;
  const double uLeft = k.cx - k.fx * std::tan(leftBearing);  // + left is towards smaller u
  const double uRight = k.cx - k.fx * std::tan(rightBearing);
  const double vSill = k.cy + k.fy * cameraHeight / doorDistance;
  const double vLintel = k.cy - k.fy * (lintelHeight - cameraHeight) / doorDistance;
  // A corner's window is blockSize wide: keep clear of the lintel's edge by a few pixels.
  a.opening = cv::Rect(cv::Point(int(std::ceil(uLeft)), int(std::ceil(vLintel)) + 4),
                       cv::Point(int(std::floor(uRight)), int(std::floor(vSill))));
  anchors_.push_back(std::move(a));
}

void DoorOpeningCheck::measure(const Anchor& a, const cv::Mat& view,
                               const geometry::RobotPose& odometry) {
  // Corners in the opening, with the quality threshold of the whole view: noise in an
  // untextured opening is no texture.
  vision::OpticalFlowSettings lk;
  lk.maxCorners = s_.maxCorners;
  lk.minDistance = 2.0;
  lk.blockSize = 3;
  lk.qualityLevel = s_.cornerQuality;
  lk.qualityOverWholeImage = true;
  cv::Mat mask = cv::Mat::zeros(a.view.size(), CV_8UC1);
  const cv::Rect inside = a.opening & cv::Rect(0, 0, mask.cols, mask.rows);
  if (inside.area() > 0) mask(inside).setTo(255);
  auto flow = vision::pyramidalLucasKanade(a.view, view, 1.0, lk, mask);
  // eq. A.3-A.4: the view turned with the base by the odometry's heading change.
  vision::purgeRotation(flow, a.k,
                        vision::levelCameraYawRotation(odometry.theta - a.odometry.theta));
  const double dx = odometry.x - a.odometry.x, dz = odometry.z - a.odometry.z;
  const double b = std::hypot(dx, dz);
  const auto& k = a.k;
  // The focus of expansion: the direction of the chord travelled, in the current view (the
  // base drives along an arc when it turns; half the heading change off the axis, 3 px for
  // 0.05 rad, is a large share of the radius of a corner near the centre of the view).
  const double chord = std::atan2(dx, dz) - odometry.theta;  // + left
  const double ex = k.cx - k.fx * std::tan(chord), ey = k.cy;
  // A heading change the odometry missed shifts every vector sideways by about fx times it
  // (eq. A.3 at the centre of the view): 1.2 px over 0.2 m on door 0 (seed 1003), which made
  // the corridor wall 2.4 m behind the door read at the plane. The vertical flow carries no such
  // shift, and a vector's horizontal flow should be x dv / y: the residual is the median of
  // du - x dv / y over the corners well off the horizon row.
  std::vector<double> shifts;
  for (const auto& f : flow.vectors) {
    const double x = f.from.x - ex, y = f.from.y - ey;
    if (std::abs(y) < std::max(4.0, 0.3 * std::hypot(x, y))) continue;
    shifts.push_back((f.to.x - f.from.x) - x * (f.to.y - f.from.y) / y);
  }
  const double shift = s_.correctResidualYaw && shifts.size() >= 5 ? median(shifts) : 0.0;
  for (const auto& f : flow.vectors) {
    // Translation by b: a point at depth Z (at the anchor) moves radially from the focus of
    // expansion, r1 / r0 = Z / (Z - b), so 1 / Z = (r1 - r0) / (r1 b) (eq. A.4).
    const double r0 = std::hypot(f.from.x - ex, f.from.y - ey);
    const double r1 = std::hypot(f.to.x - shift - ex, f.to.y - ey);
    if (r1 < 6.0) continue;  // too close to the focus of expansion
    rho_.push_back(a.doorDistance * (r1 - r0) / (r1 * b));
  }
  ++baselines_;
  distance_.push_back(a.doorDistance);
}

double DoorOpeningCheck::medianDistance() const {
  return median(distance_);
}

DoorOpeningVerdict DoorOpeningCheck::verdict() const {
  if ((int(rho_.size()) >= s_.minVectors && baselines_ >= s_.minBaselines) ||
      frames_ >= s_.maxFrames)
    return decideNow();
  return DoorOpeningVerdict::Undecided;
}

DoorOpeningVerdict DoorOpeningCheck::decideNow() const {
  if (!textured()) return DoorOpeningVerdict::Closed;
  // Depth beyond the plane > openBeyond  <=>  rho < d / (d + openBeyond).
  const double d = medianDistance();
  return median(rho_) < d / (d + s_.openBeyond) ? DoorOpeningVerdict::Open
                                                : DoorOpeningVerdict::Closed;
}

std::string DoorOpeningCheck::explain() const {
  char buf[200];
  if (!textured()) {
    std::snprintf(buf, sizeof buf,
                  "homogeneous opening: %zu corners tracked over %d baselines in %d frames (no "
                  "depth seen through it)",
                  rho_.size(), baselines_, frames_);
    return buf;
  }
  const double rho = median(rho_), d = medianDistance();
  if (rho > 1e-3)
    std::snprintf(buf, sizeof buf,
                  "median depth %.2f m beyond the door plane (rho %.2f over %zu corners in %d "
                  "baselines)",
                  d / rho - d, rho, rho_.size(), baselines_);
  else
    std::snprintf(buf, sizeof buf,
                  "no depth: the opening does not approach (rho %.2f over %zu corners in %d "
                  "baselines)",
                  rho, rho_.size(), baselines_);
  return buf;
}

}  // namespace visnav::navigation
