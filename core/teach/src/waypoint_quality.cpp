#include "visnav/teach/waypoint_quality.h"

#include <cstdio>

namespace visnav::teach {

namespace {
std::string fixed2(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", x);
  return buf;
}
}  // namespace

bool WaypointQuality::weak() const {
  for (const auto& v : views)
    if (!v.warnings.empty()) return true;
  return false;
}

std::vector<std::string> WaypointQuality::warnings() const {
  std::vector<std::string> all;
  for (const auto& v : views)
    for (const auto& w : v.warnings) all.push_back(v.camera + ": " + w);
  return all;
}

std::vector<std::string> qualityWarnings(const vision::ViewCriteria& c,
                                         std::optional<std::size_t> shared,
                                         const QualityThresholds& t) {
  std::vector<std::string> w;
  if (c.count < t.minFeatures)
    w.push_back(std::to_string(c.count) + " features (< " + std::to_string(t.minFeatures) + ")");
  if (c.entropyU < t.minEntropy)
    w.push_back("E_u " + fixed2(c.entropyU) + " (< " + fixed2(t.minEntropy) +
                "): features bunched in few columns");
  if (c.entropyV < t.minEntropy)
    w.push_back("E_v " + fixed2(c.entropyV) + " (< " + fixed2(t.minEntropy) +
                "): features bunched in few rows");
  if (shared && *shared < t.minShared)
    w.push_back(std::to_string(*shared) + " features shared with the previous waypoint (< " +
                std::to_string(t.minShared) + ")");
  return w;
}

ViewQuality assessView(const std::string& camera, const vision::FeatureSet& features,
                       const vision::CriteriaImage& image, const vision::FeatureSet* previous,
                       const vision::Matcher& matcher, const QualityThresholds& thresholds) {
  ViewQuality q;
  q.camera = camera;
  q.criteria = vision::viewCriteria(features, image);
  if (previous) {
    // Features of another extractor cannot be compared: nothing is shared then.
    if (previous->kind == features.kind && !previous->empty() && !features.empty())
      q.sharedWithPrevious = matcher.match(features, *previous).size();
    else
      q.sharedWithPrevious = 0;
  }
  q.warnings = qualityWarnings(q.criteria, q.sharedWithPrevious, thresholds);
  return q;
}

}  // namespace visnav::teach
