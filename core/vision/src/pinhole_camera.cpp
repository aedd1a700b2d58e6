#include "visnav/vision/pinhole_camera.h"

#include <cmath>
#include <opencv2/calib3d.hpp>

#include "visnav/vision/vision_error.h"

namespace visnav::vision {

PinholeCamera::PinholeCamera(geometry::CameraIntrinsics k) : k_(k) {
  if (!(k_.fx > 0) || !(k_.fy > 0) || !std::isfinite(k_.cx) || !std::isfinite(k_.cy))
    throw VisionError("PinholeCamera: focal lengths must be positive and finite");
}

cv::Matx33d PinholeCamera::cameraMatrix() const {
  return {k_.fx, 0, k_.cx, 0, k_.fy, k_.cy, 0, 0, 1};
}

std::optional<cv::Point2d> PinholeCamera::project(const Eigen::Vector3d& p_c) const {
  if (!(p_c.z() > 0)) return std::nullopt;
  const double x = p_c.x() / p_c.z(), y = p_c.y() / p_c.z();  // eq. 2.1 with lambda = 1
  const auto& d = k_.distortion;                              // k1 k2 p1 p2 k3
  const double r2 = x * x + y * y;
  const double radial = 1 + d[0] * r2 + d[1] * r2 * r2 + d[4] * r2 * r2 * r2;
  const double xd = x * radial + 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x);
  const double yd = y * radial + d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y;
  return cv::Point2d(k_.fx * xd + k_.cx, k_.fy * yd + k_.cy);  // eq. 2.2 (no skew)
}

cv::Point2d PinholeCamera::normalise(cv::Point2d pixel) const {
  if (!k_.hasDistortion()) return {(pixel.x - k_.cx) / k_.fx, (pixel.y - k_.cy) / k_.fy};
  std::vector<cv::Point2d> in{pixel}, out;
  const cv::Mat dist(1, 5, CV_64F, const_cast<double*>(k_.distortion.data()));
  cv::undistortPoints(in, out, cv::Mat(cameraMatrix()), dist, cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-12));
  return out.front();
}

Eigen::Vector3d PinholeCamera::unproject(cv::Point2d pixel) const {
  const cv::Point2d n = normalise(pixel);
  return Eigen::Vector3d(n.x, n.y, 1.0).normalized();
}

std::vector<cv::Point2f> PinholeCamera::undistortPoints(
    const std::vector<cv::Point2f>& pixels) const {
  if (!k_.hasDistortion() || pixels.empty()) return pixels;
  std::vector<cv::Point2f> out;
  const cv::Mat dist(1, 5, CV_64F, const_cast<double*>(k_.distortion.data()));
  const cv::Mat K(cameraMatrix());
  cv::undistortPoints(pixels, out, K, dist, cv::noArray(), K,
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-12));
  return out;
}

}  // namespace visnav::vision
