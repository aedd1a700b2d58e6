#include "visnav/navigation/docking_behaviour.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/core/mat.hpp>
#include <stdexcept>

namespace visnav::navigation {

std::optional<std::array<PlanePoint, 4>> captureDockingReference(
    const DockingMarkerDetector& detector, const cv::Mat& image, double pan, double tilt,
    std::string* why) {
  const auto d = detector.detect(image, pan, tilt);
  if (why) *why = d.reason;
  if (!d.found) return std::nullopt;
  return d.virtualPoints;
}

DockingBehaviour::DockingBehaviour(DockingMarkerDetector detector,
                                   JacobianHomingController controller,
                                   const std::array<PlanePoint, 4>& reference,
                                   DockingBehaviourSettings settings)
    : detector_(std::move(detector)), controller_(std::move(controller)), settings_(settings) {
  controller_.setReference(reference);
  referenceDepth_ = templateDepth(detector_.dockingTemplate(), reference);
}

void DockingBehaviour::reset() {
  controller_.reset();
  last_ = {};
  detection_ = {};
  output_ = {};
  lastSequence_ = 0;
  seen_ = done_ = false;
  started_ = false;
  backOffUntil_.reset();
  lastSeenTime_ = -1.0;
}

BehaviourOutput DockingBehaviour::hold(const BehaviourInput& in, const std::string& why) {
  BehaviourOutput o;
  o.active = true;  // docking holds the motors: the base stops while it cannot see the dock
  o.reason = "docking: " + why;
  if (settings_.searchPan || settings_.searchTilt) {
    GazeRates g;
    if (settings_.searchPan)
      g.pan = std::clamp(settings_.gazeGain * (*settings_.searchPan - in.pan),
                         -settings_.maxPanRate, settings_.maxPanRate);
    if (settings_.searchTilt)
      g.tilt = std::clamp(settings_.gazeGain * (*settings_.searchTilt - in.tilt),
                          -settings_.maxTiltRate, settings_.maxTiltRate);
    o.gaze = g;
  }
  if (lastSeenTime_ < 0) lastSeenTime_ = in.time;
  if (in.time - lastSeenTime_ > settings_.lostTimeout) {
    o.progress = BehaviourProgress::Failed;
    o.reason += " (for more than " + std::to_string(int(settings_.lostTimeout)) + " s)";
  }
  return o;
}

BehaviourOutput DockingBehaviour::step(const BehaviourInput& in) {
  if (done_) return output_;
  if (!in.panTiltImage || in.panTiltImage->empty()) return output_ = hold(in, "no pan-tilt image");
  if (seen_ && in.panTiltSequence == lastSequence_) return output_;  // no new image yet
  seen_ = true;
  lastSequence_ = in.panTiltSequence;

  detection_ = detector_.detect(*in.panTiltImage, in.pan, in.tilt);
  if (!detection_.found) return output_ = hold(in, "markers not found: " + detection_.reason);
  const double depth = templateDepth(detector_.dockingTemplate(), detection_.virtualPoints);
  if (!started_) {
    started_ = true;
    if (depth - referenceDepth_ < settings_.minStartGap)
      backOffUntil_ = referenceDepth_ + settings_.backOffGap;
  }
  if (backOffUntil_ && depth >= *backOffUntil_) backOffUntil_.reset();

  BehaviourOutput o;
  o.active = true;
  if (backOffUntil_) {
    lastSeenTime_ = in.time;
    o.twist = {-settings_.backOffSpeed, 0.0};
    char buf[128];
    std::snprintf(
        buf, sizeof buf,
        "docking: backing off into the docking basin: template %.2f m ahead, until %.2f m", depth,
        *backOffUntil_);
    o.reason = buf;
  } else {
    last_ = controller_.step(detection_.virtualPoints);
    if (!last_.valid) return output_ = hold(in, last_.reason);
    lastSeenTime_ = in.time;
    o.twist = last_.twist;
    o.reason = "docking: " + last_.reason;
  }
  // Gaze (sec. 4.3 for (a)): look at the markers' centroid on the virtual plane; feed forward
  // the base's turn so the template stays put while the robot rotates.
  double cx = 0, cy = 0;
  for (const auto& p : detection_.virtualPoints) {
    cx += 0.25 * p.x;
    cy += 0.25 * p.y;
  }
  const double panWanted = -std::atan(cx);  // x right on the plane, pan + left
  const double tiltWanted =
      std::clamp(-std::atan2(cy, std::sqrt(1.0 + cx * cx)), settings_.minTilt, settings_.maxTilt);
  GazeRates g;
  g.pan = std::clamp(settings_.gazeGain * (panWanted - in.pan) - o.twist.omega,
                     -settings_.maxPanRate, settings_.maxPanRate);
  g.tilt = std::clamp(settings_.gazeGain * (tiltWanted - in.tilt), -settings_.maxTiltRate,
                      settings_.maxTiltRate);
  o.gaze = g;
  if (!backOffUntil_ && last_.converged) {
    o.twist = {};
    o.gaze = GazeRates{};
    o.progress = BehaviourProgress::Done;
    done_ = true;
  }
  return output_ = o;
}

}  // namespace visnav::navigation
