#include "visnav/vision/feature_extractor.h"

#include <opencv2/features2d.hpp>

#include "visnav/vision/image_check.h"
#include "visnav/vision/vision_error.h"

namespace visnav::vision {

struct FeatureExtractor::Impl {
  cv::Ptr<cv::Feature2D> detector;
};

FeatureExtractor::FeatureExtractor(FeatureExtractorSettings settings)
    : settings_(settings), impl_(std::make_unique<Impl>()) {
  if (settings_.maxFeatures < 0) throw VisionError("FeatureExtractor: maxFeatures must be >= 0");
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
  } else {
    impl_->detector->detectAndCompute(grey, mask, keypoints, out.descriptors);
  }
  if (keypoints.empty()) out.descriptors.release();
  out.features.reserve(keypoints.size());
  for (const auto& k : keypoints) out.features.push_back(AugmentedFeature::fromKeyPoint(k));
  return out;
}

}  // namespace visnav::vision
