#pragma once
// Test-only map: `count` nodes `spacing` m apart along +z (names a, b, c, ...), directed
// corridor edges a -> b -> c ...; the last node a room when `lastIsRoom`.

#include <cstdint>
#include <string>
#include <vector>

#include "visnav/store/database.h"
#include "visnav/store/map_repository.h"

namespace visnav::mission::testing {

inline std::int64_t makeChainMap(store::Database& db, const std::string& name,
                                 std::vector<std::int64_t>& nodes, int count = 3,
                                 double spacing = 1.5, bool lastIsRoom = true) {
  store::MapRepository maps(db);
  const auto map = maps.createMap(name);
  for (int i = 0; i < count; ++i) {
    store::NodeRecord n;
    n.mapId = map;
    n.type = lastIsRoom && i == count - 1 ? store::NodeType::Room : store::NodeType::Corridor;
    n.name = std::string(1, char('a' + i));
    n.pose = {0.0, spacing * i, 0.0};
    nodes.push_back(maps.addNode(n));
  }
  for (int i = 0; i + 1 < count; ++i) {
    store::EdgeRecord e;
    e.mapId = map;
    e.fromNode = nodes[std::size_t(i)];
    e.toNode = nodes[std::size_t(i + 1)];
    e.type = store::EdgeType::Corridor;
    maps.addEdge(e);
  }
  return map;
}

}  // namespace visnav::mission::testing
