#pragma once
// Visual homing as a mission layer (sec. 4.4, 4.5): wraps VisualHoming and
//  - hands the reference view it homes on to the perception pipeline, which matches the
//    pan-tilt features against ONE reference view (app/common/perception_control.h): on its
//    first step, after reset(), and whenever the ReferenceViewSwitch moves on (sec. 4.4.4);
//  - optionally stays passive until the waypoint's view is in sight (engageMatches), so that on
//    a corridor edge corridor centering drives below it until the target node's features are
//    matched, and homing then takes the motors (fig. 3.6: homing > corridor centering).
// Plain C++: the sink is a callback, the engine side is the caller's.
//
//   auto layer = std::make_shared<HomingLayer>(homing,
//       [perception](auto view) { perception->setReference(std::move(view)); });

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "visnav/geometry/robot_pose.h"
#include "visnav/navigation/visual_homing.h"

namespace visnav::navigation {

/// Receives the reference view the perception pipeline should match against from now on.
using ReferenceSink = std::function<void(std::shared_ptr<const vision::FeatureSet>)>;

struct HomingLayerSettings {
  /// Passive while fewer of the frame's features match the active reference; 0 = always active
  /// (as VisualHoming). Once engaged, homing keeps the motors until the matches fall below
  /// half of it (hysteresis).
  int engageMatches = 0;
  /// ... and while fewer than this share of the reference view's features are matched (the
  /// "enough of its features visible" of sec. 4.4.4, as ReferenceSwitchSettings::minFraction);
  /// half of it once engaged. Only with engageMatches > 0. A view down a corridor is matched
  /// by a few dozen far features long before the homing controller can use it (docs/missions.md).
  double engageFraction = 0.0;
  /// The share applies only until the robot has driven this far (odometry, m, since the layer's
  /// first step); after it the matches alone engage. 0 = always. Near the end of a taught edge
  /// the view cannot be far away: after the lowest layer's taught course (taught_course.h) the
  /// robot stands near the node, and homing is what is left to bring it there.
  double fractionUntilDistance = 0.0;
};

class HomingLayer final : public Behaviour {
 public:
  /// Throws std::invalid_argument for a null homing or sink.
  HomingLayer(std::shared_ptr<VisualHoming> homing, ReferenceSink sink,
              HomingLayerSettings settings = {});

  std::string name() const override { return homing_->name(); }
  BehaviourOutput step(const BehaviourInput& input) override;
  void reset() override;

  const VisualHoming& homing() const { return *homing_; }
  /// How many reference views were handed to the sink so far.
  int handovers() const { return handovers_; }
  bool engaged() const { return engaged_; }

 private:
  void offer();
  std::shared_ptr<VisualHoming> homing_;
  ReferenceSink sink_;
  HomingLayerSettings s_;
  const vision::FeatureSet* handed_ = nullptr;
  int handovers_ = 0;
  bool engaged_ = false;
  std::optional<geometry::RobotPose> last_;  ///< odometry of the previous step
  double driven_ = 0.0;                      ///< m since the first step
};

}  // namespace visnav::navigation
