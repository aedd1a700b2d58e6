#pragma once
// Route planning (sec. 3.1): Dijkstra over the directed map graph with the edges' costs. A
// route is a list of legs, one per edge, each carrying what Navigation needs to travel it: the
// edge type, its behaviour set and its failure policy (retry n, wait s, replan, abort).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "visnav/navigation/topological_graph.h"

namespace visnav::navigation {

struct RouteLeg {
  std::int64_t edgeId = 0;
  std::int64_t from = 0;
  std::int64_t to = 0;
  store::EdgeType type = store::EdgeType::Corridor;
  std::vector<std::string> behaviours;  ///< the edge's own, else defaultBehaviours(type)
  store::FailurePolicy failurePolicy;
  double cost = 0.0;
};

struct Route {
  std::int64_t start = 0;
  std::int64_t goal = 0;
  std::vector<RouteLeg> legs;  ///< empty when start == goal
  double cost = 0.0;
  std::vector<std::int64_t> nodes() const;  ///< start, then each leg's `to`
};

struct PlanResult {
  std::optional<Route> route;
  std::string error;  ///< why there is no route, naming both nodes
  bool ok() const { return route.has_value(); }
};

/// The behaviour set an edge type selects when the edge names none (sec. 3.1-3.3): corridor ->
/// corridor_following, obstacle_avoidance, turn_around; door -> door_passing,
/// obstacle_avoidance; open space -> homing, obstacle_avoidance.
std::vector<std::string> defaultBehaviours(store::EdgeType type);

/// Cheapest route start -> goal (ties: fewer legs, then lower node ids). Unknown nodes, an
/// unreachable goal or a negative cost give an error result, never an exception.
PlanResult planRoute(const TopologicalGraph& graph, std::int64_t start, std::int64_t goal);

}  // namespace visnav::navigation
