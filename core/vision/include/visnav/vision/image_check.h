#pragma once
// Input checks shared by the vision steps: refuse images they cannot use with a message.

#include <opencv2/core/mat.hpp>

namespace visnav::vision {

/// Throws ImageError unless `image` is non-empty, CV_8UC1 or CV_8UC3 and, when expected has
/// width and height > 0, of exactly that size. `who` names the step in the message.
void requireImage(const char* who, const cv::Mat& image, cv::Size expected = {});

/// Grey copy (or view) of a CV_8UC1 / CV_8UC3 (BGR) image.
cv::Mat toGrey(const cv::Mat& image);

}  // namespace visnav::vision
