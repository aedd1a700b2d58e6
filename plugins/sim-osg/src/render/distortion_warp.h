#pragma once
// Lens distortion for rendered perspective images (OpenCV's k1, k2, p1, p2, k3 model,
// eq. 2.2-2.3). GL renders an ideal pinhole, so a distorted camera K is rendered as a slightly
// larger undistorted image K' (same fx, fy; the principal point shifted by the margin) that
// covers every ray the distorted image sees. Then a remap fills each distorted pixel (u, v)
// from K'-pixel K'(undistort(K^-1 (u, v))), reading GL's bottom-up rows directly (the flip is
// folded into the map). The map is computed once per K and cached.
// Private to src/render.

#include <array>
#include <opencv2/core/mat.hpp>

#include "visnav/geometry/camera_intrinsics.h"

namespace visnav::simosg {

class DistortionWarp {
 public:
  /// The undistorted intrinsics to render for distorted `k`; rebuilds the map when k changes.
  const geometry::CameraIntrinsics& prepare(const geometry::CameraIntrinsics& k);
  /// The distorted image (top row first, k's size) from the rendered bottom-up K' image.
  void apply(const cv::Mat& renderedBottomUp, cv::Mat& distorted) const;

 private:
  geometry::CameraIntrinsics distorted_{}, rendered_{};
  bool valid_ = false;
  cv::Mat mapXY_, mapInterpolation_;
};

/// Normalised undistorted coordinates of distorted normalised (xd, yd) (fixed-point inverse of
/// eq. 2.2-2.3, as cv::undistortPoints).
cv::Point2d undistortNormalised(const cv::Point2d& distorted, const std::array<double, 5>& d);

}  // namespace visnav::simosg
