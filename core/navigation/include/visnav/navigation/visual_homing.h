#pragma once
// Visual homing to a waypoint's monocular reference view (thesis sec. 4.4) as a Behaviour: the
// matched features of the pan-tilt image and the reference view go onto the virtual camera plane
// (sec. 4.2), a selectable HomingControl turns them into a base command (eq. 4.15 saturated)
// and the gaze controller (sec. 4.3) keeps them in view. An edge may carry a sequence of
// reference views; the ReferenceViewSwitch moves along it (sec. 4.4.4).
//
// Active whenever it has a reference view: below the controller's minimum features it holds
// still (active, zero twist, the reason). Done once the controller converged on the last view,
// from image errors alone.
//
// The perception pipeline matches against one reference view at a time: activeReference()
// says which one; until the frame's matches are against it the behaviour holds still.

#include <memory>
#include <string>
#include <vector>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/navigation/behaviour.h"
#include "visnav/navigation/gaze_controller.h"
#include "visnav/navigation/homing_controller.h"
#include "visnav/navigation/reference_view_switch.h"

namespace visnav::vision {
struct FeatureSet;
}

namespace visnav::navigation {

/// One taught monocular reference view.
struct HomingReference {
  std::shared_ptr<const vision::FeatureSet> view;  ///< pan-tilt features at the waypoint
  double pan = 0.0, tilt = 0.0;                    ///< joints when it was taken, rad
  /// Features of the omni view taught with it (for the switch); may be null for the first.
  std::shared_ptr<const vision::FeatureSet> omni;
  std::string name;
};

struct VisualHomingSettings {
  geometry::CameraIntrinsics camera;  ///< the pan-tilt camera
  GazeSettings gaze;
  bool gazeControl = true;
  /// Map points onto the virtual camera plane with the joints (false = raw image points, as if
  /// pan = tilt = 0: the negative control of sec. 4.2).
  bool virtualPlane = true;
  /// Map the features with the joints of their own image and turn them by the odometry's yaw
  /// since (FeatureProducts::pan/tilt/robotYaw); false = with the joints of the current cycle
  /// (the negative control: features half a second old steer by a stale heading).
  bool compensateAge = true;
  ReferenceSwitchSettings switching;
  double dt = 0.1;  ///< s, the step period when the input times do not give one
};

class VisualHoming final : public Behaviour {
 public:
  VisualHoming(std::unique_ptr<HomingControl> controller, VisualHomingSettings settings);

  std::string name() const override { return "visual homing"; }
  BehaviourOutput step(const BehaviourInput& input) override;
  void reset() override;

  /// A new edge: the sequence of reference views (clears progress).
  void setReferences(std::vector<HomingReference> refs);
  const HomingReference* activeReference() const;
  std::size_t activeIndex() const { return switch_.current(); }
  /// An omni observation: counts the next view's omni features matched in `omni`.
  void observeOmni(const vision::FeatureSet& omni);
  /// The same with a count from elsewhere (visible of total).
  void observeOmniCount(int visible, int total);

  const HomingControl& controller() const { return *controller_; }
  const HomingCommand& lastCommand() const { return last_; }
  const GazeStep& lastGaze() const { return lastGaze_; }
  /// Pairs of the last step, on the virtual plane.
  const std::vector<HomingPair>& lastPairs() const { return pairs_; }

 private:
  BehaviourOutput hold(std::string why);
  void onSwitch();

  std::unique_ptr<HomingControl> controller_;
  VisualHomingSettings s_;
  std::vector<HomingReference> refs_;
  ReferenceViewSwitch switch_{0};
  HomingCommand last_;
  GazeStep lastGaze_;
  std::vector<HomingPair> pairs_;
  double lastTime_ = -1.0;
  bool done_ = false;
};

/// A controller of the given kind with default settings. Jacobian: controller (a) on natural
/// features (4 well-spread matched features as its template, homing_jacobian_controller.h);
/// for the docking station's markers construct JacobianHomingControl with its template.
std::unique_ptr<HomingControl> makeHomingControl(HomingController kind);

}  // namespace visnav::navigation
