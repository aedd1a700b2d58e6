#pragma once
// Topological localization (sec. 3.1, 4.4.4 b-c). Continuing localization compares the current
// view with the last recognised node and its ten topological neighbours; when none of them is
// recognised (or the robot is lost) global localization asks the place index for a shortlist
// over all nodes and ranks it with the exact similarity. Not thread-safe: one engine task owns
// it; operator requests go through relocalizeHere / relocalizeAt.
//
//   Localizer loc(TopologicalGraph(maps.graph(id)), loadPlaces(views, id).places);
//   const LocalizationStatus s = loc.localize(extractor.extract(omniImage));

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/navigation/localization_status.h"
#include "visnav/navigation/omni_heading.h"
#include "visnav/navigation/place.h"
#include "visnav/navigation/place_index.h"
#include "visnav/navigation/recognition_rule.h"
#include "visnav/navigation/topological_graph.h"
#include "visnav/vision/matcher.h"

namespace visnav::navigation {

struct LocalizerSettings {
  store::CameraKind camera = store::CameraKind::Omni;  ///< which reference views to compare
  RecognitionThresholds thresholds;
  double ratio = 0.8;      ///< Lowe ratio of the similarity
  int neighbourhood = 10;  ///< continuing localization: topological neighbours
  int shortlist = 5;       ///< global localization: places ranked exactly
  /// Continuing localization: recognising a node that is neither the last node nor one of its
  /// successors (going back against the edge direction, or jumping past unrecognised nodes)
  /// needs this factor over the best of those.
  double jumpDominance = 2.0;
  /// Continuing localization: leaving the last node for another recognised node needs this
  /// factor over the last node's similarity; below it the robot is on the edge between them.
  double switchMargin = 1.25;
  PlaceIndexSettings index;
  /// An edge's progress needs s_from + s_to at least this.
  double edgeEvidence = 0.04;
  /// LOST after this many steps in a row whose best candidate stays below `lostBelow`.
  int lostAfter = 5;
  double lostBelow = 0.03;
  /// The omni camera of the views: when set, a step at a node also measures the robot's heading
  /// relative to the node's taught omni view (LocalizationStatus::headingToNode, omni_heading.h).
  std::optional<geometry::ParabolicOmniModel> omni;
  OmniHeadingSettings heading;
};

class Localizer {
 public:
  /// `places` may lack some nodes (no views, damaged): those are never recognised. Throws
  /// NavigationError when a place names a node that is not in `graph`.
  Localizer(TopologicalGraph graph, std::vector<Place> places, LocalizerSettings settings = {});
  ~Localizer();
  Localizer(Localizer&&) noexcept;
  Localizer& operator=(Localizer&&) noexcept;

  LocalizationStatus localize(const vision::FeatureSet& current);

  /// Operator: "relocalize here" — forget the last node; the next step localizes globally.
  void relocalizeHere();
  /// Operator: "relocalize at node N" — continue from N (NavigationError if N is unknown).
  void relocalizeAt(std::int64_t nodeId);

  /// The exact similarity of `current` to every place, most similar first (the reference the
  /// index is measured against: every node compared, by nodeSimilarityByProducts, which equals
  /// the brute-force Matcher's ratio test; for tests and benchmarks).
  std::vector<Activation> exhaustive(const vision::FeatureSet& current) const;
  /// Global step alone (index shortlist ranked exactly), without changing the state.
  std::vector<Activation> global(const vision::FeatureSet& current) const;

  const TopologicalGraph& graph() const { return graph_; }
  std::optional<std::int64_t> lastNode() const { return lastNode_; }
  const LocalizerSettings& settings() const { return settings_; }

 private:
  std::vector<Activation> compare(const vision::FeatureSet& current,
                                  const std::vector<std::int64_t>& nodes) const;
  std::optional<double> headingTo(const vision::FeatureSet& current, std::int64_t node) const;

  TopologicalGraph graph_;
  std::vector<Place> places_;
  std::map<std::int64_t, std::size_t> placeOf_;
  LocalizerSettings settings_;
  std::unique_ptr<PlaceIndex> index_;
  std::optional<std::int64_t> lastNode_;
  int weakSteps_ = 0;
  std::uint64_t sequence_ = 0;
};

}  // namespace visnav::navigation
