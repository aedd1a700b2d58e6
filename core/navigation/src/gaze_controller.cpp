#include "visnav/navigation/gaze_controller.h"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>

namespace visnav::navigation {

double limitJointRate(double rate, double q, const JointRange& r, double maxRate, double dt) {
  if (!std::isfinite(rate)) return 0.0;
  rate = std::clamp(rate, -maxRate, maxRate);
  if (dt > 0) rate = std::clamp(rate, (r.min - q) / dt, (r.max - q) / dt);
  if (q >= r.max) rate = std::min(rate, 0.0);
  if (q <= r.min) rate = std::max(rate, 0.0);
  return rate;
}

GazeStep GazeController::step(const std::vector<HomingPair>& pairs, const geometry::Twist2D& base,
                              double pan, double tilt, double dt) const {
  GazeStep out;
  // Feed-forward: cancel the base rotation (the scene turns by -omega about the vertical).
  double panRate = s_.feedForward ? -base.omega : 0.0, tiltRate = 0.0;
  if (!pairs.empty()) {
    // The reference centroid on the plane.
    double rx = 0, ry = 0, cx = 0, cy = 0;
    for (const auto& p : pairs) {
      rx += p.xRef;
      ry += p.yRef;
      cx += p.xCur;
      cy += p.yCur;
    }
    const double n = double(pairs.size());
    PlanePoint centroid{cx / n, cy / n};
    if (s_.useHomography && pairs.size() >= 4) {
      // eq. 4.7: the virtual centroid, H x_ref_cog on the current virtual plane.
      std::vector<cv::Point2d> ref, cur;
      for (const auto& p : pairs) {
        ref.emplace_back(p.xRef, p.yRef);
        cur.emplace_back(p.xCur, p.yCur);
      }
      const cv::Mat h = cv::findHomography(ref, cur, cv::RANSAC, s_.ransacThreshold);
      if (!h.empty()) {
        const cv::Matx33d hm = h;
        const cv::Vec3d m = hm * cv::Vec3d(rx / n, ry / n, 1.0);
        if (std::abs(m[2]) > 1e-9 && std::isfinite(m[0] / m[2]) && std::isfinite(m[1] / m[2]))
          centroid = {m[0] / m[2], m[1] / m[2]};
      }
    }
    out.centroidImage = plane_.toImage(centroid, pan, tilt);
    if (out.centroidImage) {
      const auto& k = plane_.camera();
      const double dPan = -(out.centroidImage->x - k.cx) / k.fx;   // eq. 4.8
      const double dTilt = -(out.centroidImage->y - k.cy) / k.fy;  // eq. 4.8
      panRate += s_.gain * dPan;
      tiltRate += s_.gain * dTilt;
      out.feedback = true;
    }
  }
  out.reason = out.feedback ? "gaze on the virtual centroid" : "gaze feed-forward only";
  out.rates.pan = limitJointRate(panRate, pan, s_.pan, s_.maxRate, dt);
  out.rates.tilt = limitJointRate(tiltRate, tilt, s_.tilt, s_.maxRate, dt);
  return out;
}

}  // namespace visnav::navigation
