#include "distortion_warp.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace visnav::simosg {

namespace {

constexpr int kMarginPx = 3;

bool sameIntrinsics(const geometry::CameraIntrinsics& a, const geometry::CameraIntrinsics& b) {
  return a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy &&
         a.cx == b.cx && a.cy == b.cy && a.distortion == b.distortion;
}

/// Distorted pixel -> undistorted pixel in the same K (no principal point shift).
cv::Point2d undistortPixel(const geometry::CameraIntrinsics& k, double u, double v) {
  const cv::Point2d n = undistortNormalised({(u - k.cx) / k.fx, (v - k.cy) / k.fy}, k.distortion);
  return {k.fx * n.x + k.cx, k.fy * n.y + k.cy};
}

}  // namespace

cv::Point2d undistortNormalised(const cv::Point2d& distorted, const std::array<double, 5>& d) {
  const double k1 = d[0], k2 = d[1], p1 = d[2], p2 = d[3], k3 = d[4];
  double x = distorted.x, y = distorted.y;
  for (int i = 0; i < 30; ++i) {
    const double r2 = x * x + y * y;
    const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double dx = 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
    const double dy = p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
    x = (distorted.x - dx) / radial;
    y = (distorted.y - dy) / radial;
  }
  return {x, y};
}

const geometry::CameraIntrinsics& DistortionWarp::prepare(const geometry::CameraIntrinsics& k) {
  if (valid_ && sameIntrinsics(k, distorted_)) return rendered_;
  // Bounds of the rays seen through the border of the distorted image.
  double minU = -0.5, maxU = k.width - 0.5, minV = -0.5, maxV = k.height - 0.5;
  auto extend = [&](double u, double v) {
    const cv::Point2d p = undistortPixel(k, u, v);
    minU = std::min(minU, p.x);
    maxU = std::max(maxU, p.x);
    minV = std::min(minV, p.y);
    maxV = std::max(maxV, p.y);
  };
  for (int u = 0; u < k.width; ++u) extend(u, 0), extend(u, k.height - 1);
  for (int v = 0; v < k.height; ++v) extend(0, v), extend(k.width - 1, v);
  // Strong barrel distortion could ask for a huge image: cap the margin at one image size.
  auto margin = [](double outside, int size) {
    return std::clamp(int(std::ceil(outside)) + kMarginPx, 0, size);
  };
  const int left = margin(-0.5 - minU, k.width), right = margin(maxU - (k.width - 0.5), k.width);
  const int top = margin(-0.5 - minV, k.height), bottom = margin(maxV - (k.height - 0.5), k.height);
  rendered_ = k;
  rendered_.distortion = {0, 0, 0, 0, 0};
  rendered_.width = k.width + left + right;
  rendered_.height = k.height + top + bottom;
  rendered_.cx = k.cx + left;
  rendered_.cy = k.cy + top;

  cv::Mat map(k.height, k.width, CV_32FC2);
  for (int v = 0; v < k.height; ++v) {
    auto* row = map.ptr<cv::Point2f>(v);
    for (int u = 0; u < k.width; ++u) {
      const cv::Point2d p = undistortPixel(k, u, v);
      const double sourceU = p.x + left, sourceV = p.y + top;
      row[u] = cv::Point2f(float(sourceU), float(rendered_.height - 1 - sourceV));  // bottom-up
    }
  }
  cv::convertMaps(map, cv::Mat(), mapXY_, mapInterpolation_, CV_16SC2);
  distorted_ = k;
  valid_ = true;
  return rendered_;
}

void DistortionWarp::apply(const cv::Mat& renderedBottomUp, cv::Mat& distorted) const {
  cv::remap(renderedBottomUp, distorted, mapXY_, mapInterpolation_, cv::INTER_LINEAR,
            cv::BORDER_CONSTANT, cv::Scalar::all(0));
}

}  // namespace visnav::simosg
