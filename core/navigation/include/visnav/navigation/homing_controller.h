#pragma once
// The controller inside visual homing (thesis sec. 4.4): from the matched features of the
// current view and the waypoint's monocular reference view, both on the virtual camera plane
// (eq. 4.3-4.6), to a base command for the differential-drive robot. Three options, selectable
// per edge:
//   Jacobian - (a) image Jacobian with the angular distortion criterion, gain eq. 4.9 and
//              motor-command fusion (table 4.1), on a known template (the docking station's
//              four markers, sec. 4.4.1);
//   Moments  - (b) image moments with behaviours B1-B4 (table 4.2, regularised);
//   Polar    - (c) homography polar control (table 4.3).
// Every implementation saturates its output (eq. 4.15) and never returns a non-finite twist.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "visnav/geometry/robot_pose.h"

namespace visnav::navigation {

enum class HomingController { Jacobian, Moments, Polar };

/// "jacobian", "moments", "polar" (the bench keys of homing_residual_m).
std::string_view homingControllerName(HomingController c);

/// One matched feature: its point in the current and in the reference view, both in NORMALISED
/// coordinates of the virtual camera plane (x = X/Z right, y = Y/Z down; the reference view
/// already lies on its own virtual plane), plus the features' scale and orientation.
struct HomingPair {
  double xCur = 0.0, yCur = 0.0;
  double xRef = 0.0, yRef = 0.0;
  double sigmaCur = 1.0, sigmaRef = 1.0;  ///< feature scale, pixels (> 0)
  double orientationChangeDeg = 0.0;      ///< phi_cur - phi_ref, wrapped to (-180, 180]
  /// Optional identity of the feature in a known template (marker index 0..3 for the docking
  /// station, controller (a)); -1 for natural features.
  int templateIndex = -1;
};

/// Which virtual camera plane the pairs are on (sec. 4.2): the vertical plane looks along the
/// robot's heading (x right, y down, optical axis = robot forward); the horizontal plane looks
/// up (x right, y = robot forward, optical axis = up). Both are fixed to the robot body at the
/// pan-tilt point, whatever the pan and tilt.
enum class VirtualPlaneKind { Vertical, Horizontal };

struct HomingStepInput {
  std::vector<HomingPair> pairs;
  VirtualPlaneKind plane = VirtualPlaneKind::Vertical;
  double dt = 0.1;  ///< s since the previous step
};

struct HomingCommand {
  geometry::Twist2D twist;  ///< saturated (eq. 4.15), always finite
  /// Converged from image errors alone (no ground truth): the errors stayed below the
  /// controller's thresholds for its required number of consecutive steps.
  bool converged = false;
  std::string reason;  ///< what the controller does or why it holds ("B2 lateral, e_x 0.12")
  /// Whether the pairs were usable (enough features, finite errors); false means: hold still.
  bool valid = false;
  /// The controller's image errors, for telemetry and plots (names in errorNames()).
  std::vector<double> errors;
};

/// Velocity limits of eq. 4.15.
struct HomingLimits {
  double vMax = 0.3;      ///< m/s
  double omegaMax = 0.6;  ///< rad/s
};

/// eq. 4.15 with the thesis's "reduced in a proportional manner": v and omega scaled by the
/// same factor so that both are within their limits (the curvature is kept). Non-finite -> 0.
geometry::Twist2D saturate(const geometry::Twist2D& twist, const HomingLimits& limits);

/// One homing controller. Stateful (convergence counters, filters): reset() before a new goal.
class HomingControl {
 public:
  virtual ~HomingControl() = default;
  virtual HomingController kind() const = 0;
  /// Fewest matched pairs the controller needs; below it the homing behaviour holds still.
  virtual int minimumFeatures() const = 0;
  virtual HomingCommand step(const HomingStepInput& input) = 0;
  virtual void reset() = 0;
  virtual std::vector<std::string> errorNames() const = 0;
};

}  // namespace visnav::navigation
