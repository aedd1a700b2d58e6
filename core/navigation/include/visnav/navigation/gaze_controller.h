#pragma once
// Gaze control of the pan-tilt camera (thesis sec. 4.3, fig. 4.4, eq. 4.7-4.8): keeps the
// features of the reference view centred in the image while the base moves, so that the
// virtual camera plane (virtual_camera_plane.h) always has features to work on.
//   feed-forward: the commanded base rotation omega turns the scene by -omega about the
//                 vertical, so the pan counter-rotates by -omega (the translation's share needs
//                 the unknown depth and is left to the feedback);
//   feedback:     the centroid of the matched reference features projected into the current
//                 view by the homography H between the reference and current virtual points
//                 (the virtual centroid, eq. 4.7), mapped back into the image at the current
//                 pan/tilt; its offset from the image centre gives the angular errors (eq. 4.8,
//                 errata sec. 4.2: the offset in v drives the tilt, in u the pan)
//                 Delta pan = -(u - c_x) / f_x,  Delta tilt = -(v - c_y) / f_y,
//                 driven to zero with a P gain.
// Rates limited; joint limits respected (a rate that would cross a limit in dt is cut to reach
// it exactly, and never points further out).

#include <optional>
#include <string>
#include <vector>

#include "visnav/navigation/behaviour.h"
#include "visnav/navigation/homing_controller.h"
#include "visnav/navigation/virtual_camera_plane.h"

namespace visnav::navigation {

struct JointRange {
  double min = 0.0, max = 0.0;  ///< rad
};

struct GazeSettings {
  double gain = 3.0;               ///< 1/s on the angular errors of eq. 4.8
  bool feedForward = true;         ///< false: feedback only (negative control)
  bool useHomography = true;       ///< false: centroid of the matched current points
  double maxRate = 1.5;            ///< rad/s per joint
  JointRange pan{-2.9, 2.9};       ///< rad (about +-166 deg)
  JointRange tilt{-0.5, 1.3};      ///< rad (-29 .. +74 deg)
  double ransacThreshold = 0.004;  ///< normalised virtual units, for the homography
};

struct GazeStep {
  GazeRates rates;
  bool feedback = false;  ///< a virtual centroid was found (else feed-forward only)
  std::optional<PlanePoint> centroidImage;  ///< virtual centroid in the current image, px
  std::string reason;
};

class GazeController {
 public:
  GazeController(const VirtualCameraPlane& plane, GazeSettings s = {}) : plane_(plane), s_(s) {}

  /// One step: `pairs` on the plane (from the current view at (pan, tilt)), the base command
  /// about to be executed, and the step's dt.
  GazeStep step(const std::vector<HomingPair>& pairs, const geometry::Twist2D& baseCommand,
                double pan, double tilt, double dt) const;
  const GazeSettings& settings() const { return s_; }
  void setPlane(const VirtualCameraPlane& plane) { plane_ = plane; }

 private:
  VirtualCameraPlane plane_;
  GazeSettings s_;
};

/// The rate that keeps q inside r within dt (and is within maxRate).
double limitJointRate(double rate, double q, const JointRange& r, double maxRate, double dt);

}  // namespace visnav::navigation
