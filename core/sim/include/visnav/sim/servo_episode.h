#pragma once
// One closed-loop servo run on the projected-feature camera and the free-flying camera, with the
// issue's iteration protocol: one image and one twist per iteration, dt = 40 ms; the oracle's
// task-space error recorded beside what the controller sees. The controller never sees the pose.

#include <string>
#include <vector>

#include "visnav/servo/visual_servo_controller.h"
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
};

ServoEpisodeResult runServoEpisode(ProjectedFeatureCamera& camera,
                                   servo::VisualServoController& controller,
                                   const Eigen::Isometry3d& wMcDesired,
                                   const Eigen::Isometry3d& wMcStart,
                                   const ServoEpisodeSettings& settings = {});

}  // namespace visnav::sim
