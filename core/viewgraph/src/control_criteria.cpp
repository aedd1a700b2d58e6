#include "visnav/viewgraph/control_criteria.h"

#include <algorithm>
#include <cmath>

#include "visnav/servo/matched_pairs.h"

namespace visnav::viewgraph {

void ErrorRanges::include(const servo::DofArray& errors) {
  for (int i = 0; i < 6; ++i)
    if (std::isfinite(errors[i])) max[i] = std::max(max[i], std::abs(errors[i]));
}

void renormalise(ControlCriteria& c, const ErrorRanges& ranges) {
  c.summedError = 0.0;
  for (int i = 0; i < 6; ++i) {
    const double r = ranges.max[i];
    c.normalisedErrors[i] = r > 0 ? std::clamp(std::abs(c.errors[i]) / r, 0.0, 1.0) : 0.0;
    c.summedError += c.normalisedErrors[i];  // eq. 6.1
  }
}

ControlCriteria controlCriteria(const ViewImage& current, const ViewImage& reference,
                                const std::vector<vision::FeatureMatch>& matches,
                                const geometry::CameraIntrinsics& camera,
                                const servo::GenericMomentsSettings& moments,
                                const ErrorRanges& ranges,
                                const vision::CorrespondenceLimits& limits) {
  ControlCriteria c;
  const auto image = vision::CriteriaImage{camera.width, camera.height, camera.cx, camera.cy};
  c.pair = vision::correspondenceCriteria(current.features, image, reference.features, image,
                                          matches, limits);
  const auto pairs = servo::matchedPairs(current.features, reference.features, matches, camera);
  const servo::MomentErrors e = servo::momentErrors(pairs, moments);
  c.valid = e.valid;
  c.reason = e.reason;
  if (e.valid) c.errors = e.e;
  renormalise(c, ranges);
  return c;
}

bool withinRanges(const ControlCriteria& c, const ErrorRanges& ranges) {
  for (int i = 0; i < 6; ++i)
    if (std::abs(c.errors[i]) > ranges.max[i]) return false;
  return true;
}

std::vector<float> networkInputs(const ControlCriteria& c, bool withCriteria) {
  std::vector<float> in;
  in.reserve(kErrorInputs + kCriteriaInputs);
  for (const double e : c.normalisedErrors) in.push_back(float(e));
  if (withCriteria) {
    const auto& v = c.pair.current;
    for (const double x :
         {c.pair.normalisedCorrespondences, v.entropyU, v.entropyV, v.centroidDeviationUNorm,
          v.centroidDeviationVNorm, v.spreadU, v.spreadV})
      in.push_back(float(x));
  }
  return in;
}

std::vector<std::string> networkInputNames(bool withCriteria) {
  std::vector<std::string> n{"df_x", "df_y", "df_z", "df_alpha", "df_beta", "df_gamma"};
  if (withCriteria)
    for (const char* s : {"C_n", "E_u", "E_v", "|u|", "|v|", "sigma_u", "sigma_v"})
      n.emplace_back(s);
  return n;
}

}  // namespace visnav::viewgraph
