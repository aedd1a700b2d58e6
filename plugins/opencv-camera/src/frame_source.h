#pragma once
// Recorded images in order with their recording time: a video file (OpenCV's decoders, the
// container's timestamps) or a folder of images (timestamps.txt, or the file names' order at a
// fixed rate). Used by RecordedCamera to replay a recording against the engine's clock.

#include <filesystem>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>

namespace visnav::cvcam {

struct TimedImage {
  cv::Mat image;
  double seconds = 0;  ///< recording time of the image
  std::string origin;  ///< file (and frame) it came from, for messages
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// The next image, or nullopt at the end. Throws std::runtime_error naming the file when an
  /// image cannot be decoded.
  virtual std::optional<TimedImage> read() = 0;
  virtual void rewind() = 0;
};

/// Throws std::runtime_error naming the file when it cannot be opened.
std::unique_ptr<FrameSource> openVideoFile(const std::filesystem::path& file, double fallbackFps);

/// Images (png, jpg, jpeg, bmp, tif, tiff, pgm, ppm) of `folder`. With a timestamps.txt in it
/// (lines "<seconds> <file name>", '#' starts a comment, as the TUM RGB-D datasets' rgb.txt) the
/// listed files at those times; otherwise every image in name order at `fps`. Throws naming the
/// folder or the timestamps line when it is unusable.
std::unique_ptr<FrameSource> openImageFolder(const std::filesystem::path& folder, double fps);

}  // namespace visnav::cvcam
