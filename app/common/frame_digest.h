#pragma once

#include <opencv2/core/mat.hpp>
#include <string>

namespace visnav::app {

/// FNV-1a 64-bit digest of an image's pixels, as 16 hex digits (for determinism checks).
std::string frameDigest(const cv::Mat& image);

}  // namespace visnav::app
