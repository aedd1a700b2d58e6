#pragma once
// The graph of reference views of an object (sec. 6.3, fig. 6.5): a node per view, an
// undirected edge where two views share at least five features, each direction of an edge
// costed by the cost model (predicted iterations from one view to the other). Dijkstra over it
// gives every view's cost to the goal, offline, as part of teach-in.

#include <Eigen/Geometry>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "visnav/viewgraph/view_image.h"

namespace visnav::viewgraph {

struct ReferenceView {
  std::string name;
  ViewImage image;
  /// Where the view was captured (the arm's kinematics, a simulator grid), object frame; only
  /// the distance-based strategy and the displays use it.
  std::optional<Eigen::Isometry3d> pose;
};

struct ViewEdge {
  int a = 0, b = 0;
  int shared = 0;       ///< features matched between the two views
  double costAB = 0.0;  ///< predicted iterations servoing from view a to reference b
  double costBA = 0.0;
};

/// Cost of servoing from view `from` (as the current image) to reference `to`, given their
/// matches (query = from, train = to).
using EdgeCost = std::function<double(const ReferenceView& from, const ReferenceView& to,
                                      const std::vector<vision::FeatureMatch>&)>;

class ReferenceViewGraph {
 public:
  int addView(ReferenceView view);
  /// Edges between every pair sharing >= minShared matches, both directions costed; a pair
  /// with an infinite cost either way gets no edge. ViewGraphError when a cost is negative or
  /// NaN (naming both views).
  void connect(const FeatureMatcher& matcher, const EdgeCost& cost, int minShared = 5);
  /// One edge as computed before (a stored graph). ViewGraphError when an end is not a view,
  /// the ends are equal, or a cost is negative or not finite.
  void addEdge(const ViewEdge& edge);

  const std::vector<ReferenceView>& views() const { return views_; }
  const ReferenceView& view(int i) const;
  const std::vector<ViewEdge>& edges() const { return edges_; }
  /// (neighbour, cost from i to it, cost from it to i) of view i.
  struct Neighbour {
    int view = 0;
    double costTo = 0.0, costFrom = 0.0;
  };
  std::vector<Neighbour> neighbours(int i) const;
  std::size_t size() const { return views_.size(); }

 private:
  std::vector<ReferenceView> views_;
  std::vector<ViewEdge> edges_;
  std::vector<std::vector<int>> incident_;  ///< edge indices per view
};

/// Every view's cheapest way to one goal view.
struct GoalPlan {
  int goal = -1;
  std::vector<double> costToGoal;  ///< infinity where the goal is unreachable
  std::vector<int> next;           ///< the next view on the way, -1 at the goal / unreachable
  std::vector<int> hops;           ///< views still to pass, 0 at the goal, -1 when unreachable
  bool reachable(int v) const { return v >= 0 && v < int(hops.size()) && hops[v] >= 0; }
  /// v, next[v], ..., goal (empty when unreachable).
  std::vector<int> pathFrom(int v) const;
};

/// Dijkstra towards `goal` (ties: fewer hops, then the lower view index). ViewGraphError for a
/// goal out of range.
GoalPlan planToGoal(const ReferenceViewGraph& graph, int goal);

}  // namespace visnav::viewgraph
