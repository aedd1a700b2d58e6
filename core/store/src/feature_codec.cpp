#include "visnav/store/feature_codec.h"

#include <cstring>
#include <opencv2/core.hpp>

#include "visnav/store/store_error.h"
#include "visnav/vision/vision_error.h"

namespace visnav::store {

FeatureBlob toFeatureBlob(const vision::FeatureSet& set) {
  FeatureBlob blob;
  blob.count = static_cast<int>(set.size());
  blob.extractor = vision::toString(set.kind);
  blob.descriptorType =
      vision::isBinaryDescriptor(set.kind) ? DescriptorType::U8 : DescriptorType::F32;
  std::vector<PackedKeypoint> kps;
  kps.reserve(set.size());
  for (const auto& f : set.features) kps.push_back({f.u, f.v, f.phi, f.sigma});
  blob.keypoints = packKeypoints(kps);
  if (set.empty() || set.descriptors.empty()) {
    blob.descriptorCols = set.descriptors.empty() ? 0 : set.descriptors.cols;
    return blob;
  }
  const int expected = blob.descriptorType == DescriptorType::U8 ? CV_8U : CV_32F;
  if (set.descriptors.type() != expected || set.descriptors.rows != blob.count)
    throw StoreError("features: descriptor matrix of " + std::to_string(set.descriptors.rows) +
                     " rows and type " + std::to_string(set.descriptors.type()) + " does not fit " +
                     std::to_string(blob.count) + " " + blob.extractor + " features");
  blob.descriptorCols = set.descriptors.cols;
  const cv::Mat d = set.descriptors.isContinuous() ? set.descriptors : set.descriptors.clone();
  blob.descriptors.resize(d.total() * d.elemSize());
  std::memcpy(blob.descriptors.data(), d.data, blob.descriptors.size());
  return blob;
}

vision::FeatureSet toFeatureSet(const FeatureBlob& blob) {
  if (const auto problem = blob.lengthProblem()) throw StoreError("features: " + *problem);
  vision::FeatureSet set;
  try {
    set.kind = vision::parseExtractorKind(blob.extractor);
  } catch (const vision::VisionError& e) {
    throw StoreError(std::string("features: extractor: ") + e.what());
  }
  const auto wanted =
      vision::isBinaryDescriptor(set.kind) ? DescriptorType::U8 : DescriptorType::F32;
  if (blob.count > 0 && blob.descriptorCols > 0 && blob.descriptorType != wanted)
    throw StoreError(
        "features: descriptor_type: " + std::string(descriptorTypeName(blob.descriptorType)) +
        " does not fit extractor " + blob.extractor);
  for (const auto& k : unpackKeypoints(blob.keypoints)) {
    vision::AugmentedFeature f;
    f.u = k[0];
    f.v = k[1];
    f.phi = k[2];
    f.sigma = k[3];
    set.features.push_back(f);
  }
  if (blob.count > 0 && blob.descriptorCols > 0) {
    const int type = blob.descriptorType == DescriptorType::U8 ? CV_8U : CV_32F;
    set.descriptors.create(blob.count, blob.descriptorCols, type);
    std::memcpy(set.descriptors.data, blob.descriptors.data(), blob.descriptors.size());
  }
  return set;
}

}  // namespace visnav::store
