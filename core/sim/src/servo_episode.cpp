#include "visnav/sim/servo_episode.h"

#include "visnav/sim/convergence_tally.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

namespace visnav::sim {

ServoEpisodeResult runServoEpisode(ProjectedFeatureCamera& camera,
                                   servo::VisualServoController& controller,
                                   const Eigen::Isometry3d& wMcDesired,
                                   const Eigen::Isometry3d& wMcStart,
                                   const ServoEpisodeSettings& s) {
  FreeCameraCarrier body(wMcStart);
  return runServoEpisode(camera, controller, wMcDesired, body, s);
}

ServoEpisodeResult runServoEpisode(ProjectedFeatureCamera& camera,
                                   servo::VisualServoController& controller,
                                   const Eigen::Isometry3d& wMcDesired, CameraCarrier& body,
                                   const ServoEpisodeSettings& s) {
  ServoEpisodeResult r;
  r.carrier = body.name();
  controller.reset();
  const ProjectedView reference = camera.view(wMcDesired);
  const Eigen::Isometry3d wMcStart = body.pose();
  const Eigen::Vector3d centre = camera.scene().centre;
  const double d0 = (wMcStart.translation() - centre).norm();
  ConvergenceTally tally(s);
  double computeMs = 0;
  std::string lastReason;
  for (int i = 0; i < s.maxIterations; ++i) {
    const ProjectedView current = camera.view(body.pose());
    auto matches = matchByIdentity(current, reference);
    if (s.loseMatches) s.loseMatches(i, matches);
    const auto t0 = std::chrono::steady_clock::now();
    const servo::ServoOutput out =
        controller.compute(current.features, reference.features, matches);
    computeMs +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ServoIterationRecord rec;
    rec.iteration = i;
    rec.task = taskSpaceError(wMcDesired, body.pose());
    rec.featureErrors = out.featureErrors;
    rec.matches = out.matches;
    rec.twist = out.twist;
    rec.state = out.state;
    rec.reason = out.reason;
    rec.distance = (body.pose().translation() - centre).norm();
    if (i == 0) r.initialMatches = out.matches;
    if (!out.reason.empty()) lastReason = out.reason;
    r.maxDistanceGrowth = std::max(r.maxDistanceGrowth, d0 > 0 ? rec.distance / d0 - 1.0 : 0.0);
    tally.record(i, rec.task, out.state);  // oracle convergence for reporting
    const CarrierStep step = body.apply(out.twist, s.dt);
    rec.nonExecutable = step.nonExecutable;
    rec.nonExecutableAxes = step.nonExecutableAxes;
    rec.jointLimitHit = step.jointLimitHit;
    rec.speedLimitHit = step.speedLimitHit;
    r.maxNonExecutableLinear = std::max(r.maxNonExecutableLinear, step.nonExecutableLinear);
    r.maxNonExecutableAngular = std::max(r.maxNonExecutableAngular, step.nonExecutableAngular);
    r.meanNonExecutableLinear += step.nonExecutableLinear;
    r.meanNonExecutableAngular += step.nonExecutableAngular;
    r.iterationsWithNonExecutable += step.nonExecutableAxes.empty() ? 0 : 1;
    r.jointLimitIterations += step.jointLimitHit ? 1 : 0;
    r.speedLimitIterations += step.speedLimitHit ? 1 : 0;
    if (s.keepTrace) r.trace.push_back(std::move(rec));
    r.iterationsRun = i + 1;
    if (tally.stopRequested()) break;
  }
  r.converged = tally.converged();
  r.iterations = tally.iterations();
  r.controllerConverged = tally.controllerConverged();
  r.controllerIterations = tally.controllerIterations();
  r.residualMm = tally.residualMm();
  r.residualDeg = tally.residualDeg();
  r.msPerIteration = r.iterationsRun > 0 ? computeMs / r.iterationsRun : 0.0;
  if (r.iterationsRun > 0) {
    r.meanNonExecutableLinear /= r.iterationsRun;
    r.meanNonExecutableAngular /= r.iterationsRun;
  }
  if (!r.converged) r.failure = tally.failure(r.iterationsRun, lastReason);
  return r;
}

}  // namespace visnav::sim
