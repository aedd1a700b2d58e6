#pragma once
// ReferenceFeatureSelection: the three stages of sec. 5.1 that keep only stable, unambiguous
// reference features: (1) similarity within the reference view, (2) angular criterion and
// epipolar constraint across auxiliary views, (3) angular criterion online.

#include <optional>
#include <vector>

#include "visnav/vision/augmented_feature.h"
#include "visnav/vision/matcher.h"

namespace visnav::vision {

struct ReferenceFeatureSelectionSettings {
  /// Stage 1: reject a reference feature whose nearest other descriptor in the reference view
  /// is closer than this fraction of the median nearest-other distance of the view.
  double similarityFraction = 0.75;
  /// Angular criterion (sec. 5.1 leaves it undefined, docs/thesis-errata.md): a match passes
  /// when its orientation change is within this many degrees of the circular median change of
  /// all matches of the view.
  double angularToleranceDeg = 15.0;
  /// Stage 2 epipolar constraint: Sampson distance of a match to the fundamental matrix
  /// estimated (RANSAC) between reference and auxiliary view, pixels.
  double maxSampsonPx = 1.5;
  /// Stage 2 needs at least this many auxiliary views (issue: >= 4, about +-10 deg around the
  /// reference pose).
  int minAuxiliaryViews = 4;
  /// Stage 2 keeps a feature only if it was matched in at least this many auxiliary views
  /// (and violated no criterion in any of them).
  int minMatchedViews = 1;
  /// Stage 3 also applies the epipolar constraint of stage 2 to the current image: F between
  /// reference and current view by RANSAC from the angularly consistent matches (>= 8),
  /// Sampson distance <= maxSampsonPx (docs/thesis-errata.md).
  bool onlineEpipolar = true;
  MatcherSettings matcher{};
};

/// Survivors of each stage, as counts (the issue asks to report them).
struct SelectionCounts {
  int candidates = 0;       ///< all features of the reference view
  int afterSimilarity = 0;  ///< stage 1
  int afterMultiView = 0;   ///< stage 2 (angular criterion + epipolar constraint)
  int auxiliaryViews = 0;
};

/// Result of the offline stages: the selected reference features and where they came from.
struct SelectedReference {
  FeatureSet features;       ///< the survivors of stages 1 and 2
  std::vector<int> indices;  ///< their indices in the original reference FeatureSet
  FeatureSet reference;      ///< the whole reference view (stage 3's ratio test sees every twin)
  SelectionCounts counts;
};

/// Result of stage 3 on one current image.
struct OnlineSelection {
  std::vector<FeatureMatch> matches;      ///< query = current, train = selected reference
  std::optional<double> medianChangeDeg;  ///< circular median orientation change (current - ref)
  int matched = 0;                        ///< matches before the angular criterion
  int survivors = 0;                      ///< after it
};

class ReferenceFeatureSelection {
 public:
  explicit ReferenceFeatureSelection(ReferenceFeatureSelectionSettings settings = {});
  const ReferenceFeatureSelectionSettings& settings() const { return settings_; }

  /// Stage 1 only: indices of the reference features that are not self-similar.
  std::vector<int> rejectSelfSimilar(const FeatureSet& reference) const;
  /// Stages 1 and 2. Throws VisionError with fewer than minAuxiliaryViews auxiliary views.
  SelectedReference selectOffline(const FeatureSet& reference,
                                  const std::vector<FeatureSet>& auxiliary) const;
  /// Stage 3: match `current` against the selected reference and keep the matches that pass
  /// the angular criterion.
  OnlineSelection selectOnline(const FeatureSet& current,
                               const FeatureSet& selectedReference) const;
  /// Stage 3 as used online (preferred): the ratio test runs against the whole reference view,
  /// so a current feature that resembles a selected feature and one of its rejected twins stays
  /// unmatched; train indices refer to selected.features.
  OnlineSelection selectOnline(const FeatureSet& current, const SelectedReference& selected) const;

 private:
  /// Angular criterion, then (onlineEpipolar) the epipolar constraint, on matches into `selected`.
  /// The fundamental matrix is estimated from `estimation` (matches into `estimationTrain`, the
  /// whole reference view) when given, else from the angularly consistent `matches`.
  OnlineSelection finishOnline(const FeatureSet& current, const FeatureSet& selected,
                               std::vector<FeatureMatch> matches,
                               const FeatureSet* estimationTrain = nullptr,
                               const std::vector<FeatureMatch>* estimation = nullptr) const;
  std::vector<FeatureMatch> epipolarInliers(const FeatureSet& query, const FeatureSet& train,
                                            const std::vector<FeatureMatch>& matches,
                                            const FeatureSet& estimationTrain,
                                            const std::vector<FeatureMatch>& estimation) const;
  ReferenceFeatureSelectionSettings settings_;
};

/// Angular criterion on a set of matches: keeps the matches whose orientation change is within
/// toleranceDeg of the circular median change; returns the kept indices into `matches`.
std::vector<std::size_t> angularCriterion(const FeatureSet& query, const FeatureSet& train,
                                          const std::vector<FeatureMatch>& matches,
                                          double toleranceDeg,
                                          std::optional<double>* medianChangeDeg = nullptr);

}  // namespace visnav::vision
