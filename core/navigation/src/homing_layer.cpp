#include "visnav/navigation/homing_layer.h"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "visnav/vision/perception_pipeline.h"

namespace visnav::navigation {

HomingLayer::HomingLayer(std::shared_ptr<VisualHoming> homing, ReferenceSink sink,
                         HomingLayerSettings settings)
    : homing_(std::move(homing)), sink_(std::move(sink)), s_(settings) {
  if (!homing_) throw std::invalid_argument("homing layer: no visual homing");
  if (!sink_) throw std::invalid_argument("homing layer: no reference sink");
}

void HomingLayer::reset() {
  homing_->reset();
  handed_ = nullptr;
  engaged_ = false;
  last_.reset();
  driven_ = 0.0;
}

void HomingLayer::offer() {
  const HomingReference* ref = homing_->activeReference();
  if (!ref || !ref->view || ref->view.get() == handed_) return;
  handed_ = ref->view.get();
  ++handovers_;
  sink_(ref->view);
}

BehaviourOutput HomingLayer::step(const BehaviourInput& in) {
  offer();
  if (s_.engageMatches > 0) {
    const HomingReference* ref = homing_->activeReference();
    int matches = 0;
    if (ref && in.perception && in.perception->features &&
        in.perception->features->reference.get() == ref->view.get())
      matches = int(in.perception->features->matches.size());
    const double scale = engaged_ ? 0.5 : 1.0;  // hysteresis
    const int needed = engaged_ ? (s_.engageMatches + 1) / 2 : s_.engageMatches;
    const std::size_t total = ref && ref->view ? ref->view->size() : 0;
    const double share = total > 0 ? double(matches) / double(total) : 0.0;
    if (last_) driven_ += std::hypot(in.odometry.x - last_->x, in.odometry.z - last_->z);
    last_ = in.odometry;
    const bool shareWaived = s_.fractionUntilDistance > 0.0 && driven_ >= s_.fractionUntilDistance;
    const bool enoughShare =
        s_.engageFraction <= 0.0 || shareWaived || share >= scale * s_.engageFraction;
    engaged_ = matches >= needed && enoughShare;
    if (!engaged_) {
      BehaviourOutput out;
      out.reason = "visual homing waits for " +
                   (ref && !ref->name.empty() ? ref->name : "its view") + ": " +
                   std::to_string(matches) + " matches";
      if (matches < needed) {
        out.reason += " < " + std::to_string(needed);
      } else {
        std::ostringstream why;
        why << " of " << total << " (" << std::fixed << std::setprecision(0) << 100.0 * share
            << " % < " << 100.0 * scale * s_.engageFraction << " %)";
        out.reason += why.str();
      }
      return out;
    }
  }
  auto out = homing_->step(in);
  offer();  // the switch may have moved on inside the step
  return out;
}

}  // namespace visnav::navigation
