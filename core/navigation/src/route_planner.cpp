#include "visnav/navigation/route_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <tuple>

namespace visnav::navigation {

std::vector<std::int64_t> Route::nodes() const {
  std::vector<std::int64_t> out{start};
  for (const auto& l : legs) out.push_back(l.to);
  return out;
}

std::vector<std::string> defaultBehaviours(store::EdgeType type) {
  switch (type) {
    case store::EdgeType::Door:
      return {"door_passing", "obstacle_avoidance"};
    case store::EdgeType::OpenSpace:
      return {"homing", "obstacle_avoidance"};
    case store::EdgeType::Corridor:
      break;
  }
  return {"corridor_following", "obstacle_avoidance", "turn_around"};
}

PlanResult planRoute(const TopologicalGraph& graph, std::int64_t start, std::int64_t goal) {
  PlanResult r;
  const std::string mapName = "map '" + graph.map().map.name + "'";
  for (const auto n : {start, goal})
    if (!graph.contains(n)) {
      r.error = "no route from " + graph.describe(start) + " to " + graph.describe(goal) + ": " +
                "node " + std::to_string(n) + " is not in " + mapName;
      return r;
    }
  for (const auto& e : graph.map().edges)
    if (!(e.cost >= 0.0) || !std::isfinite(e.cost)) {
      r.error = "no route from " + graph.describe(start) + " to " + graph.describe(goal) +
                ": edge " + std::to_string(e.id) + " has cost " + std::to_string(e.cost) +
                " (must be finite and >= 0)";
      return r;
    }
  // Dijkstra; the key (cost, legs, node) makes equal-cost choices deterministic.
  using Key = std::tuple<double, int, std::int64_t>;
  std::priority_queue<Key, std::vector<Key>, std::greater<>> open;
  std::map<std::int64_t, std::pair<double, int>> best;
  std::map<std::int64_t, const store::EdgeRecord*> via;
  std::map<std::int64_t, bool> done;
  best[start] = {0.0, 0};
  open.emplace(0.0, 0, start);
  while (!open.empty()) {
    const auto [cost, legs, n] = open.top();
    open.pop();
    if (done[n]) continue;
    done[n] = true;
    if (n == goal) break;
    for (const auto* e : graph.outgoing(n)) {
      const std::pair<double, int> candidate{cost + e->cost, legs + 1};
      const auto it = best.find(e->toNode);
      if (it == best.end() || candidate < it->second) {
        best[e->toNode] = candidate;
        via[e->toNode] = e;
        open.emplace(candidate.first, candidate.second, e->toNode);
      }
    }
  }
  if (!done[goal]) {
    std::size_t reachable = 0;
    for (const auto& [id, d] : done) reachable += d ? 1 : 0;
    r.error = "no route from " + graph.describe(start) + " to " + graph.describe(goal) + " in " +
              mapName + ": no chain of directed edges leads there (" +
              std::to_string(reachable - 1) + " other nodes are reachable from " +
              graph.describe(start) + ")";
    return r;
  }
  Route route;
  route.start = start;
  route.goal = goal;
  route.cost = best[goal].first;
  for (auto n = goal; n != start;) {
    const auto* e = via.at(n);
    route.legs.push_back({e->id, e->fromNode, e->toNode, e->type,
                          e->behaviours.empty() ? defaultBehaviours(e->type) : e->behaviours,
                          e->failurePolicy, e->cost});
    n = e->fromNode;
  }
  std::reverse(route.legs.begin(), route.legs.end());
  r.route = std::move(route);
  return r;
}

}  // namespace visnav::navigation
