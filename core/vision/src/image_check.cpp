#include "visnav/vision/image_check.h"

#include <opencv2/imgproc.hpp>
#include <string>

#include "visnav/vision/vision_error.h"

namespace visnav::vision {

namespace {
std::string sizeText(cv::Size s) {
  return std::to_string(s.width) + "x" + std::to_string(s.height);
}
}  // namespace

void requireImage(const char* who, const cv::Mat& image, cv::Size expected) {
  if (image.empty()) throw ImageError(std::string(who) + ": empty image");
  if (image.type() != CV_8UC1 && image.type() != CV_8UC3)
    throw ImageError(std::string(who) + ": image type " + cv::typeToString(image.type()) +
                     " not supported (need CV_8UC1 grey or CV_8UC3 BGR)");
  if (expected.width > 0 && expected.height > 0 && image.size() != expected)
    throw ImageError(std::string(who) + ": image is " + sizeText(image.size()) + ", expected " +
                     sizeText(expected));
}

cv::Mat toGrey(const cv::Mat& image) {
  if (image.channels() == 1) return image;
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

}  // namespace visnav::vision
