// The mission's progress and ETA (docs/missions.md "Progress and ETA"): the taught lengths of
// the route's legs, the odometer along the current leg, or the views' own estimate of the edge's
// progress when localization gives one (fig. 3.3).
#include <algorithm>

#include "visnav/mission/mission_executor.h"

namespace visnav::mission {

void MissionExecutor::updateProgress(const MissionInput& in) {
  if (!route_ || status_.state == MissionState::Idle) return;
  double total = 0.0, done = 0.0;
  for (std::size_t i = 0; i < route_->legs.size(); ++i) {
    const double len = legLength(route_->legs[i]);
    total += len;
    if (static_cast<int>(i) < status_.leg) done += len;
  }
  if (status_.state == MissionState::Traversing && status_.leg >= 0) {
    const auto& l = route_->legs[static_cast<std::size_t>(status_.leg)];
    const double len = legLength(l);
    double p = std::clamp((status_.numbers.distanceMetres - legStartDistance_) / len, 0.0, 0.95);
    const auto& loc = in.localization;
    if (loc && loc->state == navigation::LocalizationState::OnEdge && loc->edgeFrom == l.from &&
        loc->edgeTo == l.to && loc->progress)
      p = std::clamp(*loc->progress, 0.0, 1.0);  // the views' own estimate wins (fig. 3.3)
    status_.edgeProgress = p;
    done += p * len;
  } else if (status_.state == MissionState::FinalHoming || status_.state == MissionState::Done) {
    done = total;
    status_.edgeProgress = status_.state == MissionState::Done ? 1.0 : 0.0;
  }
  status_.routeProgress = total > 0.0 ? done / total : (status_.state == MissionState::Done);
  if (!isTerminal(status_.state) && settings_.nominalSpeed > 0.0)
    status_.etaSeconds = (total - done) / settings_.nominalSpeed;
}

}  // namespace visnav::mission
