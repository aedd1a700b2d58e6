#pragma once
// Online choice of the reference view during global servoing (sec. 6.3), three strategies:
//
//   ORVS (optimal): every fifth cycle, over the views matchable now (>= 5 matches) among the
//     current reference and its graph neighbours, total = predicted cost to the view (the cost
//     model on the live criteria) + its offline cost to the goal weighted by (1 + w x hops to
//     the goal); switch to the cheapest once it was the cheapest in two consecutive
//     evaluations (the hysteresis; off = weight 0 and one evaluation, the negative control).
//     With hysteresis a view it has left is no candidate again (mirror-image views of equal
//     cost could take turns). A reference the run has reached (the training convergence rule
//     holds) that no candidate beats hands over to its successor on the offline plan: a view
//     whose neighbours all lie outside the cost model's ranges would otherwise hold the camera
//     there (docs/viewgraph.md).
//   FCRVS (fixed convergence): the static Dijkstra path from the first view; switch to the next
//     view on it once the run to the current one meets the training convergence rule.
//   DBRVS (distance based): every fifth cycle, over every view, the matchable one whose pose is
//   closest
//     to the goal view's, translation plus rotation (the thesis's upper bound: it uses the
//     views' poses).
//
// All three start at the best view by their own rule over every view, and re-choose at once
// when the current reference falls below the minimum matches, or when its moments have been
// invalid (e.g. nearly collinear matches) for three cycles. A view is a candidate only when the
// local controller could servo to it now (enough matches, valid moments).

#include <string>
#include <vector>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/servo/generic_moments.h"
#include "visnav/viewgraph/cost_model.h"
#include "visnav/viewgraph/reference_view_graph.h"
#include "visnav/viewgraph/training_convergence.h"

namespace visnav::viewgraph {

enum class SwitchStrategy { Optimal, FixedConvergence, DistanceBased };
std::string toString(SwitchStrategy s);  ///< "orvs", "fcrvs", "dbrvs"
/// ViewGraphError naming the accepted values.
SwitchStrategy parseSwitchStrategy(const std::string& name);

struct SwitchingSettings {
  SwitchStrategy strategy = SwitchStrategy::Optimal;
  int evaluationPeriod = 5;  ///< cycles between evaluations
  bool hysteresis = true;
  int confirmations = 2;   ///< consecutive evaluations a better view must win
  double hopWeight = 0.1;  ///< cost to goal x (1 + hopWeight x hops)
  int minMatches = 5;
  double convergenceFraction = 0.1;  ///< FCRVS: training_convergence.h
  /// ORVS: a reached reference that no candidate beats hands over to its planned successor
  /// (false: the negative control, it may hold there).
  bool handOverReached = true;
  /// DBRVS: distance between two capture poses = |translation| + radius x rotation angle (m per
  /// rad, about the distance to the object: views that only turn are apart too).
  double distanceRadius = 0.5;
};

struct SwitchCandidate {
  int view = -1;
  int matches = 0;
  double toView = 0.0;  ///< predicted iterations from the current image
  double toGoal = 0.0;  ///< offline cost to the goal
  double total = 0.0;   ///< the strategy's score, lower is better
};

struct SwitchEvaluation {
  int cycle = 0;
  int reference = -1;  ///< before the evaluation
  int best = -1;
  bool switched = false;
  std::vector<SwitchCandidate> candidates;
};

class ViewSwitcher {
 public:
  ViewSwitcher(const ReferenceViewGraph& graph, GoalPlan plan, const CostModel& model,
               const geometry::CameraIntrinsics& camera, servo::GenericMomentsSettings moments,
               FeatureMatcher matcher, SwitchingSettings settings = {});

  /// One control cycle: the reference view to servo to now, -1 when no view is matchable.
  int update(const ViewImage& current);
  int reference() const { return reference_; }
  bool switchedLastUpdate() const { return switched_; }
  const std::vector<SwitchEvaluation>& evaluations() const { return evaluations_; }
  /// The references in the order they were taken (each switch appends one).
  const std::vector<int>& sequence() const { return sequence_; }
  /// How often the most often entered view was entered (1 = no view re-entered).
  int maxEntries() const;
  const SwitchingSettings& settings() const { return settings_; }
  const GoalPlan& plan() const { return plan_; }

 private:
  SwitchCandidate candidate(const ViewImage& current, int view) const;
  std::vector<SwitchCandidate> evaluate(const ViewImage& current, bool everyView) const;
  void take(int view);
  static double totalOf(const std::vector<SwitchCandidate>& candidates, int view);

  const ReferenceViewGraph& graph_;
  GoalPlan plan_;
  const CostModel& model_;
  geometry::CameraIntrinsics camera_;
  servo::GenericMomentsSettings moments_;
  FeatureMatcher matcher_;
  SwitchingSettings settings_;
  int cycle_ = 0;
  int reference_ = -1;
  bool switched_ = false;
  int pending_ = -1, pendingCount_ = 0;
  int invalidCycles_ = 0;        ///< consecutive cycles the reference's moments were invalid
  std::vector<int> staticPath_;  ///< FCRVS
  TrainingConvergence convergence_;
  std::vector<SwitchEvaluation> evaluations_;
  std::vector<int> sequence_;
};

/// Edge costs by the cost model: the criteria of (from, to) predicted. A pair whose moments
/// cannot be computed, or whose errors lie beyond the model's training ranges, costs infinity:
/// no edge.
EdgeCost costModelEdgeCost(const CostModel& model, const geometry::CameraIntrinsics& camera,
                           const servo::GenericMomentsSettings& moments);

}  // namespace visnav::viewgraph
