#pragma once
// The states of the mission executor (docs/missions.md has the transition table).

#include <string_view>

namespace visnav::mission {

enum class MissionState {
  Idle,              ///< no goal
  Localizing,        ///< waiting for localization to recognise a node
  Planning,          ///< route from the recognised node to the goal
  Traversing,        ///< edge i of n with the edge's behaviour set
  FinalHoming,       ///< homing on the goal node's reference view
  Done,              ///< arrived (terminal)
  Paused,            ///< operator pause: stopped, remembers where it was
  Aborted,           ///< operator abort or an edge's "abort" failure policy (terminal)
  EStopped,          ///< the engine's emergency stop is latched: stopped, resume relocalizes
  Lost,              ///< localization LOST: stopped, bounded relocalization attempts
  AwaitingOperator,  ///< relocalization gave up: the operator says where the robot is
  Failed,            ///< no route, or the failure policy gave up (terminal)
};

std::string_view stateName(MissionState state);
/// Done, Aborted, Failed: the run is over.
bool isTerminal(MissionState state);
/// States in which the robot moves (a layer stack runs): Traversing, FinalHoming.
bool isDriving(MissionState state);

}  // namespace visnav::mission
