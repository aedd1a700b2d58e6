#pragma once
// Pinhole camera with intrinsics K and radial/tangential distortion (eq. 2.1-2.3; OpenCV's
// distortion model k1 k2 p1 p2 k3). Pixels as in docs/frames.md.

#include <Eigen/Core>
#include <opencv2/core/types.hpp>
#include <optional>
#include <vector>

#include "visnav/geometry/camera_intrinsics.h"

namespace visnav::vision {

class PinholeCamera {
 public:
  explicit PinholeCamera(geometry::CameraIntrinsics k = {});
  const geometry::CameraIntrinsics& intrinsics() const { return k_; }
  cv::Matx33d cameraMatrix() const;
  cv::Size imageSize() const { return {k_.width, k_.height}; }

  /// Pixel of a point in the camera frame (x right, y down, z forward), distortion applied;
  /// nullopt behind the camera (z <= 0).
  std::optional<cv::Point2d> project(const Eigen::Vector3d& p_c) const;
  /// Normalised, undistorted image coordinates (x/z, y/z) of a pixel (eq. 2.2 inverse with the
  /// distortion removed iteratively).
  cv::Point2d normalise(cv::Point2d pixel) const;
  /// Unit ray in the camera frame through a pixel.
  Eigen::Vector3d unproject(cv::Point2d pixel) const;
  /// Pixels with the distortion removed (as seen by the same K without distortion).
  std::vector<cv::Point2f> undistortPoints(const std::vector<cv::Point2f>& pixels) const;

 private:
  geometry::CameraIntrinsics k_;
};

}  // namespace visnav::vision
