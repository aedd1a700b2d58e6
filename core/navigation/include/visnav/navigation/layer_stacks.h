#pragma once
// The subsumption layer stack per node type (thesis fig. 3.6, sec. 4.5): the coordination layer
// adapts the lower layers to the type of the next node the plan leads to. Highest first:
//   corridor: turn around > obstacle avoidance > visual homing > corridor centering
//   door:     obstacle avoidance that ignores the door posts > door passing (the modified
//             obstacle avoidance looks only at the door opening, so it stays passive while the
//             opening is free and stops the robot before anything standing in it)
//   room:     turn around > obstacle avoidance > visual homing
// Homing and door passing are built elsewhere and handed in; a null one is left out of the
// stack. The turn-around and obstacle-avoidance layers of one stack share one ReactiveMemory.

#include <memory>
#include <string>

#include "visnav/navigation/corridor_centering.h"
#include "visnav/navigation/obstacle_avoidance.h"
#include "visnav/navigation/subsumption_arbiter.h"
#include "visnav/navigation/turn_around.h"
#include "visnav/store/map_records.h"

namespace visnav::navigation {

struct ReactiveSettings {
  TurnAroundSettings turnAround;
  ObstacleAvoidanceSettings obstacleAvoidance;  ///< ignorePosts is set for the door stack
  CorridorCenteringSettings corridorCentering;
  ReactiveMemorySettings memory;
};

/// The layers for the next node's type, highest first. `homing` / `doorPassing` may be null.
std::shared_ptr<SubsumptionArbiter> makeLayerStack(store::NodeType nodeType,
                                                   std::shared_ptr<Behaviour> homing,
                                                   std::shared_ptr<Behaviour> doorPassing,
                                                   const ReactiveSettings& settings = {});

/// "corridor: turn around > obstacle avoidance > corridor centering" (for logs and docs).
std::string describeLayerStack(store::NodeType nodeType, const SubsumptionArbiter& stack);

}  // namespace visnav::navigation
