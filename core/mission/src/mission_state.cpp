#include <cstdio>

#include "visnav/mission/mission_event.h"
#include "visnav/mission/mission_state.h"

namespace visnav::mission {

std::string_view stateName(MissionState state) {
  switch (state) {
    case MissionState::Idle:
      return "idle";
    case MissionState::Localizing:
      return "localizing";
    case MissionState::Planning:
      return "planning";
    case MissionState::Traversing:
      return "traversing";
    case MissionState::FinalHoming:
      return "final homing";
    case MissionState::Done:
      return "done";
    case MissionState::Paused:
      return "paused";
    case MissionState::Aborted:
      return "aborted";
    case MissionState::EStopped:
      return "e-stopped";
    case MissionState::Lost:
      return "lost";
    case MissionState::AwaitingOperator:
      return "awaiting operator";
    case MissionState::Failed:
      return "failed";
  }
  return "?";
}

bool isTerminal(MissionState state) {
  return state == MissionState::Done || state == MissionState::Aborted ||
         state == MissionState::Failed;
}

bool isDriving(MissionState state) {
  return state == MissionState::Traversing || state == MissionState::FinalHoming;
}

std::string MissionEvent::line() const {
  const char* lv = level == EventLevel::Info      ? "info"
                   : level == EventLevel::Warning ? "warning"
                                                  : "fault";
  char head[48];
  std::snprintf(head, sizeof head, "%.2f s %s: ", time, lv);
  return head + text;
}

}  // namespace visnav::mission
