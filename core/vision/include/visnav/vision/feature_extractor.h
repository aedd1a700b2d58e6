#pragma once
// FeatureExtractor: augmented features from an image with SIFT (default), ORB or AKAZE,
// selectable at run time (sec. 2.2, 5.1).

#include <memory>
#include <opencv2/core/mat.hpp>

#include "visnav/vision/augmented_feature.h"

namespace visnav::vision {

struct FeatureExtractorSettings {
  ExtractorKind kind = ExtractorKind::Sift;
  /// Keep at most this many features (strongest by response); 0 = no limit. SIFT and ORB
  /// apply it inside the detector, AKAZE after detection.
  int maxFeatures = 1000;
  /// When width and height are > 0, images of another size are refused (ImageError).
  cv::Size expectedSize{};
  /// SIFT only: first octave of the scale space. -1 = OpenCV's default (Lowe's): the image is
  /// upsampled x2 and the finest octave lives at twice the resolution (about 4x the pyramid
  /// work). 0 (default) = the pyramid starts at the image's own resolution (VLFeat's default);
  /// OpenCV 4.6 has no such option, so SIFT runs on the image reduced 2x by area averaging
  /// (its internal x2 upsampling brings it back to the image's resolution) and keypoints are
  /// mapped back (u = 2u' + 0.5, size x2). docs/perception.md gives the measured cost and
  /// accuracy of both.
  int siftFirstOctave = 0;
};

class FeatureExtractor {
 public:
  explicit FeatureExtractor(FeatureExtractorSettings settings = {});
  ~FeatureExtractor();
  FeatureExtractor(FeatureExtractor&&) noexcept;
  FeatureExtractor& operator=(FeatureExtractor&&) noexcept;

  const FeatureExtractorSettings& settings() const { return settings_; }

  /// Detect and describe. `image` is CV_8UC1 or CV_8UC3 BGR (ImageError otherwise); `mask`
  /// (optional, CV_8UC1, same size) limits detection. An image without texture gives an empty
  /// set, never an error.
  FeatureSet extract(const cv::Mat& image, const cv::Mat& mask = {}) const;

 private:
  struct Impl;
  FeatureExtractorSettings settings_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace visnav::vision
