#include "epipolar_motion.h"

#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/calib3d.hpp>

namespace visnav::navigation {

EpipolarMotion epipolarMotion(const std::vector<HomingPair>& pairs, VirtualPlaneKind plane,
                              double focal, double thresholdPx) {
  EpipolarMotion out;
  if (pairs.size() < 8) {
    out.reason = "too few pairs for an essential matrix: " + std::to_string(pairs.size()) + " < 8";
    return out;
  }
  std::vector<cv::Point2d> ref, cur;
  for (const auto& p : pairs) {
    ref.emplace_back(focal * p.xRef, focal * p.yRef);
    cur.emplace_back(focal * p.xCur, focal * p.yCur);
  }
  const cv::Matx33d k(focal, 0, 0, 0, focal, 0, 0, 0, 1);
  cv::Mat mask;
  const cv::Mat e = cv::findEssentialMat(ref, cur, k, cv::RANSAC, 0.999, thresholdPx, mask);
  if (e.rows != 3 || e.cols != 3) {
    out.reason = "no essential matrix (RANSAC found no consensus)";
    return out;
  }
  cv::Mat r, t;
  // Cheirality: of the four (R, t) of E the one with the inliers in front of both cameras.
  const int front = cv::recoverPose(e, ref, cur, k, r, t, mask);
  if (front < 8) {
    out.reason = "essential matrix: " + std::to_string(front) + " points in front of both views";
    return out;
  }
  Eigen::Matrix3d rr;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rr(i, j) = r.at<double>(i, j);
  out.translation = Eigen::Vector3d(t.at<double>(0), t.at<double>(1), t.at<double>(2));
  // Planar motion: keep the rotation about the up axis (y down on the vertical plane, the
  // optical axis z on the horizontal one), the least-squares yaw of R.
  if (plane == VirtualPlaneKind::Vertical) {
    out.yaw = std::atan2(rr(0, 2) - rr(2, 0), rr(0, 0) + rr(2, 2));
    out.rotation = Eigen::AngleAxisd(out.yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
  } else {
    out.yaw = std::atan2(rr(1, 0) - rr(0, 1), rr(0, 0) + rr(1, 1));
    out.rotation = Eigen::AngleAxisd(out.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  for (int i = 0; i < mask.rows; ++i)
    if (mask.at<unsigned char>(i)) out.inlierIndex.push_back(i);
  out.inliers = int(out.inlierIndex.size());
  out.valid = std::isfinite(out.yaw) && out.translation.allFinite();
  if (!out.valid) out.reason = "non-finite essential-matrix motion";
  return out;
}

}  // namespace visnav::navigation
