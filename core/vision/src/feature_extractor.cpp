#include "visnav/vision/feature_extractor.h"

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "visnav/vision/image_check.h"
#include "visnav/vision/vision_error.h"

namespace visnav::vision {

struct FeatureExtractor::Impl {
  cv::Ptr<cv::Feature2D> detector;
};

FeatureExtractor::FeatureExtractor(FeatureExtractorSettings settings)
    : settings_(settings), impl_(std::make_unique<Impl>()) {
  if (settings_.maxFeatures < 0) throw VisionError("FeatureExtractor: maxFeatures must be >= 0");
  if (settings_.siftFirstOctave != -1 && settings_.siftFirstOctave != 0)
    throw VisionError("FeatureExtractor: siftFirstOctave must be -1 or 0");
  switch (settings_.kind) {
    case ExtractorKind::Sift:
      impl_->detector = cv::SIFT::create(settings_.maxFeatures);
      break;
    case ExtractorKind::Orb:
      impl_->detector = cv::ORB::create(settings_.maxFeatures > 0 ? settings_.maxFeatures : 100000);
      break;
    case ExtractorKind::Akaze:
      impl_->detector = cv::AKAZE::create();
      break;
  }
}

FeatureExtractor::~FeatureExtractor() = default;
FeatureExtractor::FeatureExtractor(FeatureExtractor&&) noexcept = default;
FeatureExtractor& FeatureExtractor::operator=(FeatureExtractor&&) noexcept = default;

FeatureSet FeatureExtractor::extract(const cv::Mat& image, const cv::Mat& mask) const {
  requireImage("FeatureExtractor::extract", image, settings_.expectedSize);
  if (!mask.empty() && (mask.type() != CV_8UC1 || mask.size() != image.size()))
    throw ImageError("FeatureExtractor::extract: mask must be CV_8UC1 of the image's size");
  const cv::Mat grey = toGrey(image);
  std::vector<cv::KeyPoint> keypoints;
  FeatureSet out;
  out.kind = settings_.kind;
  if (settings_.kind == ExtractorKind::Akaze) {
    impl_->detector->detect(grey, keypoints, mask);
    if (settings_.maxFeatures > 0)
      cv::KeyPointsFilter::retainBest(keypoints, settings_.maxFeatures);
    if (!keypoints.empty()) impl_->detector->compute(grey, keypoints, out.descriptors);
  } else if (settings_.kind == ExtractorKind::Sift && settings_.siftFirstOctave == 0 &&
             grey.cols >= 2 && grey.rows >= 2) {
    // First octave at the image's resolution: OpenCV's SIFT upsamples its input x2, so give it
    // the image reduced 2x (area averaging) and map the keypoints back. The band above the
    // half image's Nyquist frequency that this drops is attenuated to < 4 % by the smallest
    // scale of octave 0 (sigma 1.6 px) anyway.
    cv::Mat half, halfMask;
    cv::resize(grey, half, cv::Size(grey.cols / 2, grey.rows / 2), 0, 0, cv::INTER_AREA);
    if (!mask.empty()) cv::resize(mask, halfMask, half.size(), 0, 0, cv::INTER_NEAREST);
    impl_->detector->detectAndCompute(half, halfMask, keypoints, out.descriptors);
    for (auto& k : keypoints) {
      k.pt = cv::Point2f(2.0f * k.pt.x + 0.5f, 2.0f * k.pt.y + 0.5f);
      k.size *= 2.0f;
      k.octave += 1;  // OpenCV packs the octave in the low byte: -1 (255) -> 0, 0 -> 1, ...
    }
  } else {
    impl_->detector->detectAndCompute(grey, mask, keypoints, out.descriptors);
  }
  if (keypoints.empty()) out.descriptors.release();
  out.features.reserve(keypoints.size());
  for (const auto& k : keypoints) out.features.push_back(AugmentedFeature::fromKeyPoint(k));
  return out;
}

}  // namespace visnav::vision
