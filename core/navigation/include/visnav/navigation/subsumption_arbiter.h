#pragma once
// Subsumption arbiter (thesis fig. 3.6, sec. 4.5): layers ordered from highest priority to
// lowest; every layer is stepped each cycle (so its memory stays current), and the highest one
// that claims the motors wins. A layer that returns a non-finite command is treated as failed
// and the arbiter outputs a stop naming it. The decision says which layer holds the motors and
// why, and what every layer reported, for telemetry and the mission console's subsumption view.

#include <memory>
#include <string>
#include <vector>

#include "visnav/navigation/behaviour.h"

namespace visnav::navigation {

struct LayerReport {
  std::string name;
  bool active = false;  ///< claimed the motors this step
  bool winner = false;  ///< holds the motors
  std::string reason;
};

struct ArbiterDecision {
  int winner = -1;         ///< index of the layer that holds the motors, -1 = none (stop)
  BehaviourOutput output;  ///< the winner's output; zero twist when none claims
  std::vector<LayerReport> layers;
  std::string fault;  ///< set when a layer produced a non-finite command
  /// "obstacle avoidance: pillar ahead-left" or "no layer active".
  std::string describe() const;
};

class SubsumptionArbiter {
 public:
  SubsumptionArbiter() = default;
  /// `layers` from highest priority to lowest.
  explicit SubsumptionArbiter(std::vector<std::shared_ptr<Behaviour>> layers);

  void addLayer(std::shared_ptr<Behaviour> layer);  ///< appended below the existing ones
  const std::vector<std::shared_ptr<Behaviour>>& layers() const { return layers_; }

  ArbiterDecision step(const BehaviourInput& input);
  void reset();

 private:
  std::vector<std::shared_ptr<Behaviour>> layers_;
};

}  // namespace visnav::navigation
