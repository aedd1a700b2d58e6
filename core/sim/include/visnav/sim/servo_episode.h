#pragma once
// One closed-loop servo run on the projected-feature camera carried by the free-flying camera or
// an eye-in-hand arm (camera_carrier.h), with the iteration protocol: one image and one
// twist per iteration, dt = 40 ms; the oracle's task-space error recorded beside what the
// controller sees. The controller never sees the pose.

#include <functional>
#include <string>
#include <vector>

#include "visnav/servo/visual_servo_controller.h"
#include "visnav/sim/camera_carrier.h"
#include "visnav/sim/free_flying_camera.h"
#include "visnav/sim/projected_feature_camera.h"

namespace visnav::sim {

struct ServoEpisodeSettings {
  double dt = 0.04;          ///< s per iteration
  int maxIterations = 750;   ///< 30 s
  int hold = 10;             ///< "converged" = within tolerance for this many iterations
  double convergedMm = 1.0;  ///< oracle tolerance for reporting
  double convergedDeg = 0.1;
  int residualWindow = 25;  ///< residual = median over the last iterations of the run
  /// Stop once the controller has reported Converged for this many iterations (so the residual
  /// window lies well after the image errors first fell below their thresholds); 0 runs
  /// maxIterations.
  int stopAfterConverged = 40;
  bool keepTrace = true;
  /// Fault injection (tests/reliability): may remove matches of iteration i before the
  /// controller sees them (an occluder, a lighting change); empty = none.
  std::function<void(int, std::vector<vision::FeatureMatch>&)> loseMatches;
};

struct ServoIterationRecord {
  int iteration = 0;
  TaskSpaceError task;  ///< oracle
  std::vector<double> featureErrors;
  int matches = 0;
  servo::CameraTwist twist;
  servo::ServoState state = servo::ServoState::HoldingStill;
  std::string reason;
  double distance = 0.0;  ///< m, camera centre to the scene centre
  /// What the carrier could not execute of `twist` (zero for the free camera).
  Twist6 nonExecutable = Twist6::Zero();
  std::string nonExecutableAxes;
  bool jointLimitHit = false, speedLimitHit = false;
};

struct ServoEpisodeResult {
  bool converged = false;  ///< oracle: within tolerance for `hold` iterations
  int iterations = -1;     ///< first iteration of that held stretch
  bool controllerConverged = false;
  int controllerIterations = -1;  ///< first iteration the controller reported Converged
  int iterationsRun = 0;
  double residualMm = 0.0;  ///< median over the last residualWindow iterations
  double residualDeg = 0.0;
  double maxDistanceGrowth = 0.0;  ///< max (d / d_0 - 1), >= 0
  int initialMatches = 0;
  double msPerIteration = 0.0;  ///< controller compute time
  std::string failure;          ///< why it did not converge
  std::vector<ServoIterationRecord> trace;
  std::string carrier = "free";          ///< CameraCarrier::name()
  double maxNonExecutableLinear = 0.0;   ///< m/s, over the run
  double maxNonExecutableAngular = 0.0;  ///< rad/s
  double meanNonExecutableLinear = 0.0;
  double meanNonExecutableAngular = 0.0;
  int iterationsWithNonExecutable = 0;  ///< iterations with a non-empty nonExecutableAxes
  int jointLimitIterations = 0, speedLimitIterations = 0;
};

ServoEpisodeResult runServoEpisode(ProjectedFeatureCamera& camera,
                                   servo::VisualServoController& controller,
                                   const Eigen::Isometry3d& wMcDesired,
                                   const Eigen::Isometry3d& wMcStart,
                                   const ServoEpisodeSettings& settings = {});

/// The same with the camera carried by `carrier` (its current pose is the start).
ServoEpisodeResult runServoEpisode(ProjectedFeatureCamera& camera,
                                   servo::VisualServoController& controller,
                                   const Eigen::Isometry3d& wMcDesired, CameraCarrier& carrier,
                                   const ServoEpisodeSettings& settings = {});

}  // namespace visnav::sim
