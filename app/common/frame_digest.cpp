#include "frame_digest.h"

#include <cstdint>
#include <cstdio>

namespace visnav::app {

std::string frameDigest(const cv::Mat& image) {
  std::uint64_t h = 1469598103934665603ull;
  for (int r = 0; r < image.rows; ++r) {
    const auto* p = image.ptr<unsigned char>(r);
    const std::size_t n = image.cols * image.elemSize();
    for (std::size_t i = 0; i < n; ++i) {
      h ^= p[i];
      h *= 1099511628211ull;
    }
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace visnav::app
