#include "global_servo_episode.h"

#include <chrono>
#include <cmath>
#include <numbers>

#include "visnav/servo/moments_controller.h"
#include "visnav/viewgraph/training_convergence.h"

namespace visnav::bench {

namespace {

constexpr double kDt = 0.04;

}  // namespace

std::vector<viewgraph::CostSample> recordCostRuns(const ViewGraphScenario& s,
                                                  const CostRunSettings& settings,
                                                  CostRunStats* stats,
                                                  const std::function<void(int, int)>& progress) {
  std::vector<viewgraph::CostSample> samples;
  CostRunStats st;
  std::mt19937_64 rng(settings.seed);
  std::uniform_int_distribution<int> pick(0, int(s.views.size()) - 1);
  servo::MomentsController controller(s.camera, s.controller);
  const viewgraph::ErrorRanges none;
  const auto& matcher = s.matcher;
  for (int run = 0; run < settings.runs; ++run) {
    if (progress) progress(run, settings.runs);
    const auto camera = viewCamera(s, settings.seed * 7919 + run);
    const int target = pick(rng);
    const auto& reference = s.views[std::size_t(target)].image;
    // A start that sees enough of the reference (bounded redraws).
    Eigen::Isometry3d start = s.trainingStart(target, rng);
    for (int k = 0; k < 20 && matcher(camera.exactView(start), reference).size() < 5; ++k)
      start = s.trainingStart(target, rng);
    const auto body = carrierAt(s, start);
    controller.reset();
    viewgraph::TrainingConvergence rule;
    std::vector<viewgraph::ControlCriteria> steps;
    int convergedAt = -1;
    for (int i = 0; i < settings.maxIterations; ++i) {
      const auto current = camera.view(body->pose());
      const auto m = matcher(current, reference);
      auto c = viewgraph::controlCriteria(current, reference, m, s.camera,
                                          controller.settings().moments, none);
      if (!c.valid) break;  // lost the reference: the run gives no samples
      if (rule.update(c.errors)) {
        convergedAt = i;
        break;
      }
      steps.push_back(std::move(c));
      body->apply(controller.compute(current.features, reference.features, m).twist, kDt);
    }
    ++st.runs;
    if (convergedAt < 0) continue;
    ++st.converged;
    for (int i = 0; i < int(steps.size()); ++i)
      samples.push_back({steps[std::size_t(i)], double(convergedAt - i), run});
  }
  st.samples = samples.size();
  if (stats) *stats = st;
  return samples;
}

GlobalServoResult runGlobalServo(const ViewGraphScenario& s,
                                 const viewgraph::ReferenceViewGraph& graph,
                                 const viewgraph::GoalPlan& plan, const viewgraph::CostModel& model,
                                 const GlobalServoSettings& settings) {
  GlobalServoResult r;
  servo::MomentsController controller(s.camera, s.controller);
  viewgraph::ViewSwitcher switcher(graph, plan, model, s.camera, controller.settings().moments,
                                   s.matcher, settings.switching);
  const auto camera = viewCamera(s, settings.seed);
  const auto body = carrierAt(s, s.start);
  const auto& matcher = s.matcher;
  double evalMs = 0.0;
  int evals = 0, idle = 0;
  for (int i = 0; i < settings.maxIterations; ++i) {
    r.iterationsRun = i + 1;
    const auto current = camera.view(body->pose());
    const std::size_t before = switcher.evaluations().size();
    const auto t0 = std::chrono::steady_clock::now();
    const int ref = switcher.update(current);
    if (switcher.evaluations().size() > before) {
      evalMs +=
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      ++evals;
    }
    if (settings.observer) {
      GlobalServoStep step;
      step.iteration = i + 1;
      step.reference = ref;
      step.switched = switcher.switchedLastUpdate();
      step.evaluated = switcher.evaluations().size() > before;
      step.lastEvaluation =
          switcher.evaluations().empty() ? nullptr : &switcher.evaluations().back();
      step.pose = body->pose();
      if (!settings.observer(step)) {
        r.failure = "stopped";
        break;
      }
    }
    if (ref < 0) {
      if (++idle > 50) {
        r.failure = "no reference view matchable for 50 iterations";
        break;
      }
      continue;
    }
    idle = 0;
    if (switcher.switchedLastUpdate()) controller.reset();
    const auto& reference = graph.view(ref).image;
    const auto out =
        controller.compute(current.features, reference.features, matcher(current, reference));
    if (ref == plan.goal && out.state == servo::ServoState::Converged) {
      r.converged = true;
      r.iterations = i + 1;
      break;
    }
    body->apply(out.twist, kDt);
  }
  r.sequence = switcher.sequence();
  r.switches = std::max(0, int(r.sequence.size()) - 1);
  r.maxEntries = switcher.maxEntries();
  for (const int v : r.sequence) r.sparseViews += s.sparse[std::size_t(v)] ? 1 : 0;
  const auto e = sim::taskSpaceError(*graph.view(plan.goal).pose, body->pose());
  r.residualMm = 1000.0 * e.translationNorm();
  r.residualDeg = e.angle() * 180.0 / std::numbers::pi;
  r.msPerSwitchEvaluation = evals > 0 ? evalMs / evals : 0.0;
  if (!r.converged && r.failure.empty())
    r.failure = "not converged on the goal view within " + std::to_string(settings.maxIterations) +
                " iterations (reference " +
                graph.view(switcher.reference() < 0 ? plan.goal : switcher.reference()).name + ")";
  return r;
}

}  // namespace visnav::bench
