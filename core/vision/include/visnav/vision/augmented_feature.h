#pragma once
// Augmented point features f_i = [u_i, v_i, phi_i, sigma_i] + keypoint descriptor (sec. 5.1).

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>
#include <string>
#include <vector>

namespace visnav::vision {

/// Which detector/descriptor produced a FeatureSet (SIFT is the thesis's default, sec. 2.2).
enum class ExtractorKind { Sift, Orb, Akaze };

/// "sift", "orb", "akaze" (case-insensitive); throws VisionError naming the accepted values.
ExtractorKind parseExtractorKind(const std::string& name);
std::string toString(ExtractorKind kind);
/// SIFT descriptors are float vectors compared with L2; ORB and AKAZE (MLDB) are binary
/// strings compared with the Hamming distance.
bool isBinaryDescriptor(ExtractorKind kind);

/// One augmented feature. Conventions (docs/frames.md, docs/perception.md):
/// - u, v: pixels, u right, v down, origin at the centre of the top-left pixel;
/// - phi: the canonical keypoint orientation in DEGREES, [0, 360), exactly as OpenCV gives it
///   (cv::KeyPoint::angle): because v points down a positive angle is CLOCKWISE as displayed;
/// - sigma: the keypoint scale in pixels = cv::KeyPoint::size / 2 (size is the diameter of the
///   described neighbourhood); sigma is proportional to 1/z for a fronto-parallel plane (fig. 5.2).
struct AugmentedFeature {
  float u = 0.f;
  float v = 0.f;
  float phi = 0.f;
  float sigma = 0.f;
  float response = 0.f;  ///< detector response (strength), for ranking
  int octave = 0;        ///< as cv::KeyPoint::octave (packed for SIFT)

  cv::Point2f point() const { return {u, v}; }
  static AugmentedFeature fromKeyPoint(const cv::KeyPoint& k);
  cv::KeyPoint toKeyPoint() const;
};

/// The features of one image: features[i] is described by row i of `descriptors`
/// (CV_32F for SIFT, CV_8U for ORB/AKAZE).
struct FeatureSet {
  ExtractorKind kind = ExtractorKind::Sift;
  std::vector<AugmentedFeature> features;
  cv::Mat descriptors;

  std::size_t size() const { return features.size(); }
  bool empty() const { return features.empty(); }
  /// The subset given by `indices` (descriptor rows copied).
  FeatureSet subset(const std::vector<int>& indices) const;
  std::vector<cv::Point2f> points() const;
};

}  // namespace visnav::vision
