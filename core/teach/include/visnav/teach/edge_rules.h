#pragma once
// The edge teach mode proposes between the previous waypoint and the new one (the operator can
// change it before capturing). Rule (docs/user-guide.md, "Teaching a map"):
//   either node is a door              -> door        (the robot passes the door)
//   both nodes are corridor nodes       -> corridor
//   otherwise (a room at either end)    -> open space
// The behaviour set of each edge type is sec. 3.1's:
//   corridor:   obstacle_avoidance, constant_velocity, corridor_centering
//   door:       obstacle_avoidance, constant_velocity, door_passing, homing
//   open space: obstacle_avoidance, constant_velocity, homing

#include <string>
#include <vector>

#include "visnav/store/map_records.h"

namespace visnav::teach {

store::EdgeType defaultEdgeType(store::NodeType from, store::NodeType to);
std::vector<std::string> defaultBehaviours(store::EdgeType type);

}  // namespace visnav::teach
