#include "image_codec.h"

#include <array>
#include <cstring>
#include <opencv2/core/mat.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "visnav/store/store_error.h"

namespace visnav::store::detail {
namespace {

constexpr std::array<unsigned char, 8> kPngSignature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
constexpr std::array<unsigned char, 3> kJpegSignature{0xFF, 0xD8, 0xFF};

template <std::size_t N>
bool startsWith(std::span<const std::byte> bytes, const std::array<unsigned char, N>& sig) {
  return bytes.size() >= N && std::memcmp(bytes.data(), sig.data(), N) == 0;
}

int channelsOf(PixelFormat format) {
  return format == PixelFormat::Gray8 ? 1 : 3;
}

}  // namespace

std::optional<std::string> imageProblem(ImageFormat format, std::span<const std::byte> bytes) {
  switch (format) {
    case ImageFormat::None:
      if (!bytes.empty())
        return "image format \"none\" but " + std::to_string(bytes.size()) + " bytes of image";
      return std::nullopt;
    case ImageFormat::Png:
      if (!startsWith(bytes, kPngSignature)) return "image: not PNG data (no PNG signature)";
      return std::nullopt;
    case ImageFormat::Jpeg:
      if (!startsWith(bytes, kJpegSignature)) return "image: not JPEG data (no JPEG signature)";
      return std::nullopt;
  }
  return "image: unknown format";
}

std::optional<std::string> rawImageProblem(const RawImage& image) {
  if (image.width <= 0 || image.height <= 0) {
    return "raw image: size " + std::to_string(image.width) + "x" + std::to_string(image.height) +
           " is empty";
  }
  const auto expected = static_cast<std::size_t>(image.width) *
                        static_cast<std::size_t>(image.height) *
                        static_cast<std::size_t>(channelsOf(image.format));
  if (image.pixels.size() != expected) {
    return "raw image: " + std::to_string(image.pixels.size()) + " bytes of pixels, " +
           std::to_string(image.width) + "x" + std::to_string(image.height) + " needs " +
           std::to_string(expected);
  }
  return std::nullopt;
}

std::vector<std::byte> encodePng(const RawImage& image) {
  if (auto problem = rawImageProblem(image)) throw StoreError("VisNav store: " + *problem);
  const int type = channelsOf(image.format) == 1 ? CV_8UC1 : CV_8UC3;
  // cv::Mat over the caller's bytes: imencode only reads them.
  const cv::Mat pixels(image.height, image.width, type,
                       const_cast<std::byte*>(image.pixels.data()));
  cv::Mat bgr;
  if (image.format == PixelFormat::Rgb8) cv::cvtColor(pixels, bgr, cv::COLOR_RGB2BGR);
  std::vector<unsigned char> out;
  const std::vector<int> params{cv::IMWRITE_PNG_COMPRESSION, 1};
  bool ok = false;
  try {
    ok = cv::imencode(".png", bgr.empty() ? pixels : bgr, out, params);
  } catch (const cv::Exception& e) {
    throw StoreError(std::string("VisNav store: PNG encoding failed: ") + e.what());
  }
  if (!ok) throw StoreError("VisNav store: PNG encoding failed");
  std::vector<std::byte> bytes(out.size());
  std::memcpy(bytes.data(), out.data(), out.size());
  return bytes;
}

}  // namespace visnav::store::detail
