#pragma once
// The directed map graph (sec. 3.1) with the queries localization and planning need: outgoing
// edges of a node and its topological neighbourhood (nodes nearest in hops, ignoring direction).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "visnav/store/map_records.h"

namespace visnav::navigation {

class TopologicalGraph {
 public:
  explicit TopologicalGraph(store::MapGraph graph);

  const store::MapGraph& map() const { return graph_; }
  bool contains(std::int64_t nodeId) const { return nodeIndex_.count(nodeId) != 0; }
  const store::NodeRecord& node(std::int64_t nodeId) const;  ///< NavigationError if unknown
  /// Edges leaving `nodeId`, by edge id.
  std::vector<const store::EdgeRecord*> outgoing(std::int64_t nodeId) const;
  /// The edge from -> to, if the map has one.
  const store::EdgeRecord* edge(std::int64_t from, std::int64_t to) const;
  /// Up to `count` other nodes closest to `nodeId` in hops over edges of either direction
  /// (breadth-first; equal hops: lower id first). Continuing localization uses count = 10.
  std::vector<std::int64_t> neighbourhood(std::int64_t nodeId, int count) const;
  /// "node 12 'lab door'" for messages.
  std::string describe(std::int64_t nodeId) const;

 private:
  store::MapGraph graph_;
  std::map<std::int64_t, std::size_t> nodeIndex_;
  std::map<std::int64_t, std::vector<std::size_t>> out_, in_;  ///< edge indices
};

}  // namespace visnav::navigation
