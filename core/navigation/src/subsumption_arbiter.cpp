#include "visnav/navigation/subsumption_arbiter.h"

#include <cmath>

namespace visnav::navigation {
namespace {

bool finite(const BehaviourOutput& o) {
  if (!std::isfinite(o.twist.v) || !std::isfinite(o.twist.omega)) return false;
  return !o.gaze || (std::isfinite(o.gaze->pan) && std::isfinite(o.gaze->tilt));
}

}  // namespace

std::string ArbiterDecision::describe() const {
  if (!fault.empty()) return fault;
  if (winner < 0 || winner >= static_cast<int>(layers.size())) return "no layer active";
  const auto& l = layers[static_cast<std::size_t>(winner)];
  return l.reason.empty() ? l.name : l.name + ": " + l.reason;
}

SubsumptionArbiter::SubsumptionArbiter(std::vector<std::shared_ptr<Behaviour>> layers)
    : layers_(std::move(layers)) {}

void SubsumptionArbiter::addLayer(std::shared_ptr<Behaviour> layer) {
  layers_.push_back(std::move(layer));
}

ArbiterDecision SubsumptionArbiter::step(const BehaviourInput& input) {
  ArbiterDecision d;
  d.layers.reserve(layers_.size());
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    BehaviourOutput out = layers_[i]->step(input);
    LayerReport r{layers_[i]->name(), out.active, false, out.reason};
    if (out.active && !finite(out)) {
      r.reason = "non-finite command";
      if (d.fault.empty()) d.fault = r.name + ": non-finite command, stopping";
    } else if (out.active && d.winner < 0 && d.fault.empty()) {
      d.winner = static_cast<int>(i);
      d.output = std::move(out);
      r.winner = true;
    }
    d.layers.push_back(std::move(r));
  }
  if (!d.fault.empty()) {  // a broken layer stops the robot, whatever its rank
    d.winner = -1;
    d.output = {};
    for (auto& l : d.layers) l.winner = false;
  }
  return d;
}

void SubsumptionArbiter::reset() {
  for (auto& l : layers_) l->reset();
}

}  // namespace visnav::navigation
