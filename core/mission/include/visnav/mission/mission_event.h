#pragma once
// One line of a mission's run log: when, how serious, what happened.

#include <string>

namespace visnav::mission {

enum class EventLevel { Info, Warning, Fault };

struct MissionEvent {
  double time = 0.0;  ///< s, clock time
  EventLevel level = EventLevel::Info;
  std::string text;  ///< "edge 2 of 5 (node 4 -> node 5): door_passing failed: door closed"
  /// "12.40 s warning: ..." as stored in mission_runs.log.
  std::string line() const;
};

}  // namespace visnav::mission
