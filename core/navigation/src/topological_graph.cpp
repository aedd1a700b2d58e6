#include "visnav/navigation/topological_graph.h"

#include <deque>
#include <set>

#include "visnav/navigation/navigation_error.h"

namespace visnav::navigation {

TopologicalGraph::TopologicalGraph(store::MapGraph graph) : graph_(std::move(graph)) {
  for (std::size_t i = 0; i < graph_.nodes.size(); ++i) nodeIndex_[graph_.nodes[i].id] = i;
  for (std::size_t i = 0; i < graph_.edges.size(); ++i) {
    const auto& e = graph_.edges[i];
    if (!contains(e.fromNode) || !contains(e.toNode))
      throw NavigationError("map '" + graph_.map.name + "': edge " + std::to_string(e.id) +
                            " joins node " + std::to_string(e.fromNode) + " to node " +
                            std::to_string(e.toNode) + ", which is not in the map");
    out_[e.fromNode].push_back(i);
    in_[e.toNode].push_back(i);
  }
}

const store::NodeRecord& TopologicalGraph::node(std::int64_t nodeId) const {
  const auto it = nodeIndex_.find(nodeId);
  if (it == nodeIndex_.end())
    throw NavigationError("node " + std::to_string(nodeId) + " is not in map '" + graph_.map.name +
                          "'");
  return graph_.nodes[it->second];
}

std::vector<const store::EdgeRecord*> TopologicalGraph::outgoing(std::int64_t nodeId) const {
  std::vector<const store::EdgeRecord*> out;
  if (const auto it = out_.find(nodeId); it != out_.end())
    for (const auto i : it->second) out.push_back(&graph_.edges[i]);
  return out;
}

const store::EdgeRecord* TopologicalGraph::edge(std::int64_t from, std::int64_t to) const {
  for (const auto* e : outgoing(from))
    if (e->toNode == to) return e;
  return nullptr;
}

std::vector<std::int64_t> TopologicalGraph::neighbourhood(std::int64_t nodeId, int count) const {
  std::vector<std::int64_t> result;
  if (!contains(nodeId) || count <= 0) return result;
  std::set<std::int64_t> seen{nodeId};
  std::vector<std::int64_t> frontier{nodeId};
  while (!frontier.empty() && static_cast<int>(result.size()) < count) {
    std::set<std::int64_t> next;  // one hop further, ordered by id
    for (const auto n : frontier) {
      for (const auto* table : {&out_, &in_}) {
        const auto it = table->find(n);
        if (it == table->end()) continue;
        for (const auto i : it->second) {
          const auto& e = graph_.edges[i];
          const auto other = e.fromNode == n ? e.toNode : e.fromNode;
          if (!seen.count(other)) next.insert(other);
        }
      }
    }
    frontier.assign(next.begin(), next.end());
    for (const auto n : frontier) {
      seen.insert(n);
      if (static_cast<int>(result.size()) < count) result.push_back(n);
    }
  }
  return result;
}

std::string TopologicalGraph::describe(std::int64_t nodeId) const {
  const auto it = nodeIndex_.find(nodeId);
  if (it == nodeIndex_.end()) return "node " + std::to_string(nodeId);
  const auto& n = graph_.nodes[it->second];
  return "node " + std::to_string(nodeId) + (n.name.empty() ? "" : " '" + n.name + "'");
}

}  // namespace visnav::navigation
