#pragma once
// The "docking" behaviour: visual homing controller (a) on the docking station's template
// (sec. 4.4.1). Each new pan-tilt image: detect the four markers (docking_marker_detector.h),
// move them onto the vertical virtual camera plane, step the Jacobian controller towards the
// reference view captured at the docking pose, and keep the template centred with the pan-tilt
// (gaze control for (a), sec. 4.3: feedback on the markers' centroid plus feed-forward of the
// base's turn). Done when the controller has converged from image errors alone; Failed when
// the markers stay out of sight (or refused) for lostTimeout. The base stops whenever the
// markers are not seen.

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "visnav/navigation/behaviour.h"
#include "visnav/navigation/docking_jacobian_controller.h"
#include "visnav/navigation/docking_marker_detector.h"

namespace visnav::navigation {

struct DockingBehaviourSettings {
  double gazeGain = 2.0;                       ///< 1/s, pan/tilt feedback on the centroid
  double maxPanRate = 1.5, maxTiltRate = 1.0;  ///< rad/s
  double minTilt = -0.52, maxTilt = 1.3;       ///< rad, the head's limits (default world)
  double lostTimeout = 3.0;                    ///< s without usable markers -> Failed
  /// Where the head looks while the markers are not in view (e.g. the reference view's pan
  /// and tilt); unset = the head holds still.
  std::optional<double> searchPan, searchTilt;
};

/// The reference view for docking: the markers of an image taken at the docking pose, on the
/// virtual plane. Empty (with `why`) when the template is not found in it.
std::optional<std::array<PlanePoint, 4>> captureDockingReference(
    const DockingMarkerDetector& detector, const cv::Mat& image, double pan, double tilt,
    std::string* why = nullptr);

class DockingBehaviour final : public Behaviour {
 public:
  /// Throws std::invalid_argument when the reference does not fit the template.
  DockingBehaviour(DockingMarkerDetector detector, JacobianHomingController controller,
                   const std::array<PlanePoint, 4>& reference,
                   DockingBehaviourSettings settings = {});

  std::string name() const override { return "docking"; }
  BehaviourOutput step(const BehaviourInput& input) override;
  void reset() override;

  /// The last controller step (telemetry, tests).
  const JacobianHomingStep& lastStep() const { return last_; }
  const DockingMarkerDetection& lastDetection() const { return detection_; }

 private:
  BehaviourOutput hold(const BehaviourInput& in, const std::string& why);

  DockingMarkerDetector detector_;
  JacobianHomingController controller_;
  DockingBehaviourSettings settings_;
  JacobianHomingStep last_;
  DockingMarkerDetection detection_;
  BehaviourOutput output_;
  std::uint64_t lastSequence_ = 0;
  bool seen_ = false, done_ = false;
  double lastSeenTime_ = -1.0;
};

}  // namespace visnav::navigation
