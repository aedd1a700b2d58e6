#include "visnav/viewgraph/reference_view_graph.h"

#include <cmath>
#include <limits>
#include <queue>
#include <tuple>

#include "visnav/viewgraph/viewgraph_error.h"

namespace visnav::viewgraph {

int ReferenceViewGraph::addView(ReferenceView v) {
  views_.push_back(std::move(v));
  incident_.emplace_back();
  return int(views_.size()) - 1;
}

const ReferenceView& ReferenceViewGraph::view(int i) const {
  if (i < 0 || i >= int(views_.size()))
    throw ViewGraphError("view graph: view " + std::to_string(i) + " does not exist (" +
                         std::to_string(views_.size()) + " views)");
  return views_[std::size_t(i)];
}

void ReferenceViewGraph::connect(const FeatureMatcher& matcher, const EdgeCost& cost,
                                 int minShared) {
  edges_.clear();
  for (auto& inc : incident_) inc.clear();
  const auto checked = [&](double c, int from, int to) {
    if (!(c >= 0))
      throw ViewGraphError("view graph: the cost from view '" + views_[from].name + "' to '" +
                           views_[to].name + "' is " + std::to_string(c) +
                           " (must be >= 0; infinity = no edge)");
    return c;
  };
  for (int a = 0; a < int(views_.size()); ++a)
    for (int b = a + 1; b < int(views_.size()); ++b) {
      const auto ab = matcher(views_[a].image, views_[b].image);
      if (int(ab.size()) < minShared) continue;
      const auto ba = matcher(views_[b].image, views_[a].image);
      ViewEdge e;
      e.a = a;
      e.b = b;
      e.shared = int(ab.size());
      e.costAB = checked(cost(views_[a], views_[b], ab), a, b);
      e.costBA = checked(cost(views_[b], views_[a], ba), b, a);
      if (std::isinf(e.costAB) || std::isinf(e.costBA)) continue;  // not servoable: no edge
      incident_[a].push_back(int(edges_.size()));
      incident_[b].push_back(int(edges_.size()));
      edges_.push_back(e);
    }
}

void ReferenceViewGraph::addEdge(const ViewEdge& e) {
  const int n = int(views_.size());
  if (e.a < 0 || e.b < 0 || e.a >= n || e.b >= n || e.a == e.b)
    throw ViewGraphError("view graph: an edge joins views " + std::to_string(e.a) + " and " +
                         std::to_string(e.b) + " of " + std::to_string(n));
  for (const double c : {e.costAB, e.costBA})
    if (!(c >= 0) || !std::isfinite(c))
      throw ViewGraphError("view graph: the edge between '" + views_[e.a].name + "' and '" +
                           views_[e.b].name + "' has cost " + std::to_string(c) +
                           " (must be finite and >= 0)");
  incident_[std::size_t(e.a)].push_back(int(edges_.size()));
  incident_[std::size_t(e.b)].push_back(int(edges_.size()));
  edges_.push_back(e);
}

std::vector<ReferenceViewGraph::Neighbour> ReferenceViewGraph::neighbours(int i) const {
  std::vector<Neighbour> out;
  for (const int k : incident_.at(std::size_t(i))) {
    const ViewEdge& e = edges_[std::size_t(k)];
    out.push_back(e.a == i ? Neighbour{e.b, e.costAB, e.costBA}
                           : Neighbour{e.a, e.costBA, e.costAB});
  }
  return out;
}

std::vector<int> GoalPlan::pathFrom(int v) const {
  std::vector<int> p;
  if (!reachable(v)) return p;
  for (int n = v; n >= 0; n = next[std::size_t(n)]) p.push_back(n);
  return p;
}

GoalPlan planToGoal(const ReferenceViewGraph& graph, int goal) {
  const int n = int(graph.size());
  if (goal < 0 || goal >= n)
    throw ViewGraphError("view graph: goal view " + std::to_string(goal) + " does not exist (" +
                         std::to_string(n) + " views)");
  GoalPlan plan;
  plan.goal = goal;
  plan.costToGoal.assign(std::size_t(n), std::numeric_limits<double>::infinity());
  plan.next.assign(std::size_t(n), -1);
  plan.hops.assign(std::size_t(n), -1);
  std::vector<bool> done(std::size_t(n), false);
  using Key = std::tuple<double, int, int>;  // cost, hops, view
  std::priority_queue<Key, std::vector<Key>, std::greater<>> open;
  plan.costToGoal[goal] = 0.0;
  plan.hops[goal] = 0;
  open.emplace(0.0, 0, goal);
  while (!open.empty()) {
    const auto [cost, hops, w] = open.top();
    open.pop();
    if (done[w]) continue;
    done[w] = true;
    // Reverse edges: a neighbour v reaches the goal through w at cost(v -> w) + cost(w).
    for (const auto& nb : graph.neighbours(w)) {
      const Key candidate{cost + nb.costFrom, hops + 1, nb.view};
      const Key current{plan.costToGoal[nb.view],
                        plan.hops[nb.view] < 0 ? 1 << 30 : plan.hops[nb.view], nb.view};
      if (!done[nb.view] && candidate < current) {
        plan.costToGoal[nb.view] = std::get<0>(candidate);
        plan.hops[nb.view] = std::get<1>(candidate);
        plan.next[nb.view] = w;
        open.push(candidate);
      }
    }
  }
  return plan;
}

}  // namespace visnav::viewgraph
