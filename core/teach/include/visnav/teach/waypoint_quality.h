#pragma once
// Waypoint quality while teaching: is a view good enough to be recognised later? Per camera view:
// feature count, entropies E_u, E_v over a 10x10 partition (eq. 6.3, 6.4 on the single view),
// spread (eq. 6.6, normalised) and the features shared with the previous waypoint's view of the
// same camera (ratio-test matches). The criteria themselves are vision::viewCriteria, the same
// code Global servoing uses.

#include <optional>
#include <string>
#include <vector>

#include "visnav/store/view_records.h"
#include "visnav/vision/matcher.h"
#include "visnav/vision/view_criteria.h"

namespace visnav::teach {

/// When a view is weak (defaults of issue 6).
struct QualityThresholds {
  std::size_t minFeatures = 80;
  double minEntropy = 0.6;    ///< for E_u and for E_v
  std::size_t minShared = 5;  ///< features shared with the previous waypoint
};

struct ViewQuality {
  std::string camera;  ///< "omni", "pantilt"
  vision::ViewCriteria criteria;
  /// Ratio-test matches with the previous waypoint's view of this camera; nullopt without one.
  std::optional<std::size_t> sharedWithPrevious;
  std::vector<std::string> warnings;  ///< empty: the view is good
};

struct WaypointQuality {
  std::vector<ViewQuality> views;
  bool weak() const;
  /// Every view's warnings, each prefixed with its camera ("pantilt: 12 features (< 80)").
  std::vector<std::string> warnings() const;
};

/// The quality of one view. `previous` are the features of the previous waypoint's view of the
/// same camera (null: no previous waypoint, nothing shared is checked).
ViewQuality assessView(const std::string& camera, const vision::FeatureSet& features,
                       const vision::CriteriaImage& image, const vision::FeatureSet* previous,
                       const vision::Matcher& matcher, const QualityThresholds& thresholds);

/// The warnings for given criteria (what assessView adds), in a fixed order: features, E_u, E_v,
/// shared.
std::vector<std::string> qualityWarnings(const vision::ViewCriteria& criteria,
                                         std::optional<std::size_t> shared,
                                         const QualityThresholds& thresholds);

}  // namespace visnav::teach
