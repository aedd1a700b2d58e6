#pragma once
// The reporting side of the servo iteration protocol (docs/servo-scenarios.md), one iteration at
// a time: "converged" = the oracle's task-space error within (convergedMm, convergedDeg) for
// `hold` iterations; when the controller first reported Converged; the stop after it has
// reported Converged for stopAfterConverged iterations; the residual as the median over the last
// residualWindow iterations. runServoEpisode and the GUI's step-wise servo loop share it.

#include <string>
#include <vector>

#include "visnav/servo/visual_servo_controller.h"
#include "visnav/sim/free_flying_camera.h"
#include "visnav/sim/servo_episode.h"

namespace visnav::sim {

class ConvergenceTally {
 public:
  explicit ConvergenceTally(const ServoEpisodeSettings& settings) : s_(settings) {}

  /// Iteration i (0, 1, ...): its oracle error and the controller's state.
  void record(int iteration, const TaskSpaceError& task, servo::ServoState state);

  bool converged() const { return converged_; }
  int iterations() const { return iterations_; }  ///< first iteration of the held stretch, -1
  bool controllerConverged() const { return controllerConverged_; }
  int controllerIterations() const { return controllerIterations_; }
  /// The controller has reported Converged long enough to end the run.
  bool stopRequested() const;
  double residualMm() const;
  double residualDeg() const;
  /// "not converged in N iterations (residual ... mm, ... deg)[; last controller note: ...]".
  std::string failure(int iterationsRun, const std::string& lastReason) const;

 private:
  ServoEpisodeSettings s_;
  std::vector<double> mm_, deg_;
  int within_ = 0, convergedFor_ = 0;
  bool converged_ = false, controllerConverged_ = false;
  int iterations_ = -1, controllerIterations_ = -1;
};

}  // namespace visnav::sim
