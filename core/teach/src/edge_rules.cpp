#include "visnav/teach/edge_rules.h"

namespace visnav::teach {

using store::EdgeType;
using store::NodeType;

EdgeType defaultEdgeType(NodeType from, NodeType to) {
  if (from == NodeType::Door || to == NodeType::Door) return EdgeType::Door;
  if (from == NodeType::Corridor && to == NodeType::Corridor) return EdgeType::Corridor;
  return EdgeType::OpenSpace;
}

std::vector<std::string> defaultBehaviours(EdgeType type) {
  switch (type) {
    case EdgeType::Corridor:
      return {"obstacle_avoidance", "constant_velocity", "corridor_centering"};
    case EdgeType::Door:
      return {"obstacle_avoidance", "constant_velocity", "door_passing", "homing"};
    case EdgeType::OpenSpace:
      return {"obstacle_avoidance", "constant_velocity", "homing"};
  }
  return {};
}

}  // namespace visnav::teach
