#include "visnav/vision/augmented_feature.h"

#include <algorithm>
#include <cctype>

#include "visnav/vision/vision_error.h"

namespace visnav::vision {

ExtractorKind parseExtractorKind(const std::string& name) {
  std::string n = name;
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::tolower(c); });
  if (n == "sift") return ExtractorKind::Sift;
  if (n == "orb") return ExtractorKind::Orb;
  if (n == "akaze") return ExtractorKind::Akaze;
  throw VisionError("unknown feature extractor '" + name + "' (known: sift, orb, akaze)");
}

std::string toString(ExtractorKind kind) {
  switch (kind) {
    case ExtractorKind::Sift:
      return "sift";
    case ExtractorKind::Orb:
      return "orb";
    case ExtractorKind::Akaze:
      return "akaze";
  }
  return "unknown";
}

bool isBinaryDescriptor(ExtractorKind kind) {
  return kind != ExtractorKind::Sift;
}

AugmentedFeature AugmentedFeature::fromKeyPoint(const cv::KeyPoint& k) {
  AugmentedFeature f;
  f.u = k.pt.x;
  f.v = k.pt.y;
  f.phi = k.angle < 0 ? 0.f : k.angle;  // -1 = "not applicable" in OpenCV
  f.sigma = 0.5f * k.size;
  f.response = k.response;
  f.octave = k.octave;
  return f;
}

cv::KeyPoint AugmentedFeature::toKeyPoint() const {
  return cv::KeyPoint(cv::Point2f(u, v), 2.f * sigma, phi, response, octave);
}

FeatureSet FeatureSet::subset(const std::vector<int>& indices) const {
  FeatureSet out;
  out.kind = kind;
  out.features.reserve(indices.size());
  if (!indices.empty() && !descriptors.empty())
    out.descriptors.create(static_cast<int>(indices.size()), descriptors.cols, descriptors.type());
  for (std::size_t r = 0; r < indices.size(); ++r) {
    out.features.push_back(features.at(static_cast<std::size_t>(indices[r])));
    if (!descriptors.empty())
      descriptors.row(indices[r]).copyTo(out.descriptors.row(static_cast<int>(r)));
  }
  return out;
}

std::vector<cv::Point2f> FeatureSet::points() const {
  std::vector<cv::Point2f> p;
  p.reserve(features.size());
  for (const auto& f : features) p.push_back(f.point());
  return p;
}

}  // namespace visnav::vision
