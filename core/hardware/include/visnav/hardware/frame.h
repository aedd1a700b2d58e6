#pragma once

#include <opencv2/core/mat.hpp>
#include <string>

#include "visnav/hardware/clock.h"

namespace visnav::hardware {

/// One camera image with its acquisition time. The image is BGR8 (CV_8UC3) unless the camera
/// says otherwise; it is never modified after it leaves the device (share it freely).
struct Frame {
  cv::Mat image;
  Time stamp{0};
  std::uint64_t sequence = 0;
};

}  // namespace visnav::hardware
