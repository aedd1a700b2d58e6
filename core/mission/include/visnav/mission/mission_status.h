#pragma once
// What the executor reports after each step: the mission console and the CLI read it (task
// product "mission"). Immutable once published.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "visnav/mission/mission_event.h"
#include "visnav/mission/mission_state.h"

namespace visnav::mission {

/// The numbers of one run, as stored in mission_runs (schema 4).
struct RunNumbers {
  double durationSeconds = 0.0;  ///< clock time from launch to the terminal state, pauses included
  double distanceMetres = 0.0;   ///< odometric path length
  std::optional<double> minTtcSeconds;  ///< smallest ttc the perception reported while driving
};

struct MissionStatus {
  double time = 0.0;
  MissionState state = MissionState::Idle;
  /// Paused / EStopped / Lost / AwaitingOperator: the state it interrupted.
  MissionState interrupted = MissionState::Idle;
  std::int64_t goal = 0;                  ///< 0 when idle
  std::vector<std::int64_t> queue;        ///< goals after this one
  std::vector<std::int64_t> route;        ///< planned nodes, start first
  int leg = -1;                           ///< index of the current edge, -1 when none
  int legs = 0;                           ///< edges of the route
  int legsDone = 0;                       ///< edges of the route traversed (all in final homing)
  std::int64_t edgeFrom = 0, edgeTo = 0;  ///< current edge
  std::vector<std::string> behaviours;    ///< the current edge's behaviour set
  double edgeProgress = 0.0;              ///< [0, 1] along the current edge
  double routeProgress = 0.0;             ///< [0, 1] along the route, by taught length
  std::optional<double> etaSeconds;       ///< remaining route length / nominal speed
  int relocalizationAttempt = 0;          ///< Lost: attempt number (1-based)
  int edgeAttempt = 1;                    ///< Traversing: 1 + retries of this edge
  int replans = 0;
  RunNumbers numbers;
  std::string reason;                ///< of the last transition
  std::vector<MissionEvent> events;  ///< this run's log, oldest first
  /// Set by whoever stores the runs (app/common/mission_task.h): the current or last run's row
  /// id (0: not stored), and why storing failed.
  std::int64_t runId = 0;
  std::string storeError;
  /// The mission reached a terminal state and no queued goal follows.
  bool finished() const { return isTerminal(state) && queue.empty(); }
};

}  // namespace visnav::mission
