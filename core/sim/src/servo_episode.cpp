#include "visnav/sim/servo_episode.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

namespace visnav::sim {

namespace {
double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  double m = *mid;
  if (v.size() % 2 == 0) m = 0.5 * (m + *std::max_element(v.begin(), mid));
  return m;
}
}  // namespace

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
  std::vector<double> mm, deg;
  int within = 0, convergedFor = 0;
  double computeMs = 0;
  std::string lastReason;
  constexpr double kDeg = 180.0 / std::numbers::pi;
  for (int i = 0; i < s.maxIterations; ++i) {
    const ProjectedView current = camera.view(body.pose());
    const auto matches = matchByIdentity(current, reference);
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
    mm.push_back(rec.task.translationNorm() * 1e3);
    deg.push_back(rec.task.angle() * kDeg);
    // oracle convergence for reporting: within tolerance for `hold` iterations
    within = (mm.back() < s.convergedMm && deg.back() < s.convergedDeg) ? within + 1 : 0;
    if (within >= s.hold && !r.converged) {
      r.converged = true;
      r.iterations = i - s.hold + 1;
    }
    if (out.state == servo::ServoState::Converged) {
      if (!r.controllerConverged) r.controllerIterations = i;
      r.controllerConverged = true;
      ++convergedFor;
    } else {
      convergedFor = 0;
    }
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
    if (s.stopAfterConverged > 0 && convergedFor >= s.stopAfterConverged) break;
  }
  const std::size_t w =
      std::min<std::size_t>(std::size_t(std::max(1, s.residualWindow)), mm.size());
  r.residualMm = median({mm.end() - std::ptrdiff_t(w), mm.end()});
  r.residualDeg = median({deg.end() - std::ptrdiff_t(w), deg.end()});
  r.msPerIteration = r.iterationsRun > 0 ? computeMs / r.iterationsRun : 0.0;
  if (r.iterationsRun > 0) {
    r.meanNonExecutableLinear /= r.iterationsRun;
    r.meanNonExecutableAngular /= r.iterationsRun;
  }
  if (!r.converged) {
    r.failure = "not converged in " + std::to_string(r.iterationsRun) + " iterations (residual " +
                std::to_string(r.residualMm) + " mm, " + std::to_string(r.residualDeg) + " deg)";
    if (!lastReason.empty()) r.failure += "; last controller note: " + lastReason;
  }
  return r;
}

}  // namespace visnav::sim
