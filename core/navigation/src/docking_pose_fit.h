#pragma once
// Private to core/navigation/src: the rigid pose of the planar docking template from its four
// image points (planar PnP). IPPE first; it can fail on exact symmetric views, then SQPnP.

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <vector>

namespace visnav::navigation::detail {

inline bool fitPlanarPose(const std::vector<cv::Point3d>& object,
                          const std::vector<cv::Point2d>& image, const cv::Matx33d& K,
                          cv::InputArray distortion, cv::Vec3d& rvec, cv::Vec3d& tvec) {
  for (const int method : {cv::SOLVEPNP_IPPE, cv::SOLVEPNP_SQPNP}) {
    try {
      if (cv::solvePnP(object, image, K, distortion, rvec, tvec, false, method) && tvec[2] > 0 &&
          std::isfinite(tvec[0]) && std::isfinite(tvec[1]))
        return true;
    } catch (const cv::Exception&) {
      // degenerate input for this method (collinear points); try the next
    }
  }
  return false;
}

}  // namespace visnav::navigation::detail
