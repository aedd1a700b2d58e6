#pragma once
// The "docking" behaviour: visual homing controller (a) on the docking station's template
// (sec. 4.4.1). Each new pan-tilt image: detect the four markers (docking_marker_detector.h),
// move them onto the vertical virtual camera plane, step the Jacobian controller towards the
// reference view captured at the docking pose, and keep the template centred with the pan-tilt
// (gaze control for (a), sec. 4.3: feedback on the markers' centroid plus feed-forward of the
// base's turn). Done when the controller has converged from image errors alone; Failed when
// the markers stay out of sight (or refused) for lostTimeout. The base stops whenever the
// markers are not seen.
//
// Controller (a) docks from 1 m behind the reference pose (bench docking_final: +-0.2 m,
// +-10 deg), but from 0.43 m behind with 9 cm of lateral error it turns 45 deg to correct it
// and loses the template (tests/navigation/test_docking.cpp). A diff-drive base cannot move
// sideways over a short distance. So when the first detection puts the template less than
// `minStartGap` farther than in the reference view (templateDepth), the base first backs
// straight off, the head on the markers, until the gap is `backOffGap`.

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
  /// m: the first detection's depth minus the reference's below this -> back off first (0: never).
  double minStartGap = 0.7;
  double backOffGap = 1.0;     ///< m, the gap the back-off ends at
  double backOffSpeed = 0.15;  ///< m/s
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
  double referenceDepth_ = 0.0;         ///< templateDepth of the reference view
  std::optional<double> backOffUntil_;  ///< depth the back-off ends at, while backing off
  bool started_ = false;                ///< the first detection has been judged
  bool seen_ = false, done_ = false;
  double lastSeenTime_ = -1.0;
};

}  // namespace visnav::navigation
