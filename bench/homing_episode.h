#pragma once
// One visual-homing run on the projected-feature simulator (no rendering): a textured poster on
// a wall, a differential-drive robot with a pinhole pan-tilt camera (docs/frames.md), the
// reference view taken at the goal, the robot started at a lateral/longitudinal offset. The
// VisualHoming behaviour sees only the features and the joints; the residual is measured here
// against ground truth. Shared by tests/navigation and `visnav-cli bench navigation --parts
// homing`.

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "visnav/navigation/homing_controller.h"
#include "visnav/navigation/homing_jacobian_controller.h"
#include "visnav/navigation/homing_moments_controller.h"
#include "visnav/navigation/homing_polar_controller.h"
#include "visnav/navigation/visual_homing.h"
#include "visnav/sim/projected_feature_camera.h"
#include "visnav/vision/matcher.h"

namespace visnav::bench {

struct HomingEpisodeSpec {
  navigation::HomingController controller = navigation::HomingController::Polar;
  std::uint64_t seed = 1;
  double lateral = 0.5;        ///< m, start offset to the LEFT of the goal (negative: right)
  double longitudinal = -3.0;  ///< m, start offset along the goal heading (negative: behind)
  double heading = 0.0;        ///< rad, start heading relative to the goal's (+ left)
  double pixelNoise = 0.3;     ///< px
  double dt = 0.1;             ///< s (homing at 10 Hz)
  double maxTime = 80.0;       ///< s of simulated time
  bool virtualPlane = true;    ///< false: the negative control of sec. 4.2
  navigation::MomentsHomingSettings moments;  ///< controller (b)
  navigation::PolarHomingSettings polar;      ///< controller (c)
  /// Controller (a): 4 well-spread matched poster features as its template, assumed on a plane
  /// at jacobian.referenceDepth (not told the poster's distance).
  navigation::JacobianHomingControlSettings jacobian;
  double posterDistance = 1.3;  ///< m from the camera at the goal to the poster
  int posterFeatures = 80;
  /// The texture on the ceiling 1.5 m above the camera, ahead of the goal, the reference view
  /// looking up at it (tilt > 45 deg): homing on the horizontal virtual plane.
  bool ceiling = false;
  /// Instead of the poster: a 2 m wide corridor, textured side walls from 2 m behind to 8 m
  /// ahead of the goal and an end wall 8 m ahead; the reference view looks level down it. The
  /// features lie on three planes, none facing the camera as one plane (the default world's
  /// corridor nodes; docs/navigation.md "Homing on several planes").
  bool corridor = false;
  int corridorFeaturesPerWall = 150;
  /// Features as the engine's schedule delivers them: a new set every `featureEverySteps` steps,
  /// extracted from the image of the period before (1: a fresh set every step).
  int featureEverySteps = 1;
  /// The late features carry the joints and the odometry yaw of their image.
  bool stampFeatures = true;
  bool compensateAge = true;  ///< VisualHomingSettings::compensateAge
  bool trace = false;         ///< print every step to stderr (debugging)
  /// Fault injection (tests/reliability): may remove matches of step `i` before the behaviour
  /// sees them (an occluder: feature loss below the controller's minimum).
  std::function<void(int i, std::vector<vision::FeatureMatch>& matches)> loseMatches;
};

/// One step of the run: what the behaviour commanded and where the robot was (ground truth).
struct HomingStepRecord {
  int step = 0;
  int matches = 0;  ///< matched pairs the behaviour saw
  geometry::Twist2D twist;
  geometry::RobotPose pose;  ///< before the command
  std::string reason;
};

struct HomingEpisodeResult {
  bool done = false;               ///< the behaviour reported Done
  double time = 0.0;               ///< s until Done (or maxTime)
  double lateralError = 0.0;       ///< m, |robot - goal| across the goal heading
  double longitudinalError = 0.0;  ///< m, along it
  double headingErrorDeg = 0.0;
  bool finite = true;              ///< every command was finite
  int holds = 0;                   ///< steps with a zero twist because of too few features
  double maxCentroidOffset = 0.0;  ///< max |offset| / size of the matched centroid in the image
  std::string reason;              ///< the last reason
  std::vector<double> omegaTail;   ///< omega of the last 50 steps, rad/s
  std::vector<HomingStepRecord> steps;  ///< every step
};

HomingEpisodeResult runHomingEpisode(const HomingEpisodeSpec& spec);

/// The corridor of HomingEpisodeSpec::corridor in the goal frame (W = the goal robot frame):
/// side walls at x = +-1 m textured from the floor to 2.2 m for z -2..8 m, an end wall at 8 m.
sim::FeatureScene corridorScene(int perWall, std::uint64_t seed);

/// wMc of the pan-tilt camera (docs/frames.md: wMr rMp(pan, tilt) pMc, the pan-tilt point at
/// (0, 1.1, 0.1) m in R).
Eigen::Isometry3d panTiltCameraPose(const geometry::RobotPose& wMr, double pan, double tilt);

}  // namespace visnav::bench
