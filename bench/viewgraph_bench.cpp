#include "viewgraph_bench.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <random>

#include "bench_machine.h"
#include "cost_model_training.h"
#include "look_then_move.h"
#include "manipulation_bench.h"
#include "pose_rendered.h"
#include "viewgraph_rendered.h"
#include "visnav/sim/feature_globe.h"

namespace visnav::bench {

namespace {

nlohmann::json strategyJson(const viewgraph::ReferenceViewGraph& g, const GlobalServoResult& r) {
  nlohmann::json j;
  j["converged"] = r.converged;
  j["iterations"] = r.iterations;
  j["switches"] = r.switches;
  j["max_entries"] = r.maxEntries;
  j["sparse_views"] = r.sparseViews;
  j["residual_mm"] = r.residualMm;
  j["residual_deg"] = r.residualDeg;
  j["ms_per_switch_eval"] = r.msPerSwitchEvaluation;
  for (const int v : r.sequence) j["sequence"].push_back(g.view(v).name);
  if (!r.failure.empty()) j["failure"] = r.failure;
  return j;
}

/// One scene: its cost model, graph and the three strategies into `scene`.
struct SceneRun {
  CostModelTraining training;
  viewgraph::ReferenceViewGraph graph;
  viewgraph::GoalPlan plan;
};

SceneRun runScene(const ViewGraphScenario& scenario, const ViewGraphBenchOptions& o,
                  nlohmann::json& scene) {
  SceneRun run;
  CostModelTrainingOptions t;
  t.runs.runs = o.runs > 0 ? o.runs : scenario.trainingRuns;
  t.runs.seed = o.seed;
  if (o.progress)
    t.progress = [&](int done, int total) {
      o.progress(scenario.name + ": training runs", done, total);
    };
  run.training = trainCostModel(scenario, t);
  scene["cost_model"] = costModelJson(run.training);
  run.graph = viewGraph(scenario, run.training.withCriteria);
  run.plan = viewgraph::planToGoal(run.graph, scenario.goal);
  scene["views"] = run.graph.size();
  scene["edges"] = run.graph.edges().size();
  for (const auto strategy :
       {viewgraph::SwitchStrategy::Optimal, viewgraph::SwitchStrategy::FixedConvergence,
        viewgraph::SwitchStrategy::DistanceBased}) {
    GlobalServoSettings s;
    s.switching.strategy = strategy;
    s.seed = o.seed;
    const auto r = runGlobalServo(scenario, run.graph, run.plan, run.training.withCriteria, s);
    const std::string key = viewgraph::toString(strategy);
    scene[key] = r.converged ? r.iterations : -1;
    scene["detail"][key] = strategyJson(run.graph, r);
  }
  // The thesis's FCRVS waited for complete convergence at each view; the switches once
  // the training rule (10 %) holds. For comparison only (no bar): the same plan at 1 %.
  GlobalServoSettings complete;
  complete.switching.strategy = viewgraph::SwitchStrategy::FixedConvergence;
  complete.switching.convergenceFraction = 0.01;
  complete.seed = o.seed;
  scene["detail"]["fcrvs_complete"] = strategyJson(
      run.graph,
      runGlobalServo(scenario, run.graph, run.plan, run.training.withCriteria, complete));
  return run;
}

/// The cuboid's bar (issue 8): ORVS <= 0.85 x FCRVS iterations, both converged.
std::vector<std::string> checkCuboid(const nlohmann::json& cu) {
  const double orvs = cu.at("orvs"), fcrvs = cu.at("fcrvs");
  if (orvs < 0 || fcrvs < 0) return {"cuboid: orvs or fcrvs did not converge"};
  if (orvs > 0.85 * fcrvs) return {"cuboid: orvs > 0.85 x fcrvs iterations"};
  return {};
}

/// The semi-cylinder's bars (issue 8): every strategy converges, ORVS <= 0.75 x DBRVS and
/// <= 0.55 x FCRVS iterations.
std::vector<std::string> checkCylinder(const nlohmann::json& cy) {
  std::vector<std::string> failed;
  const double orvs = cy.at("orvs"), fcrvs = cy.at("fcrvs"), dbrvs = cy.at("dbrvs");
  if (orvs < 0 || fcrvs < 0 || dbrvs < 0) {
    failed.push_back("cylinder: a strategy did not converge");
    return failed;
  }
  if (orvs > 0.75 * dbrvs) failed.push_back("cylinder: orvs > 0.75 x dbrvs iterations");
  if (orvs > 0.55 * fcrvs) failed.push_back("cylinder: orvs > 0.55 x fcrvs iterations");
  return failed;
}

/// The globe's bars (issue 8): every strategy converges, ORVS <= 0.6 x FCRVS and <= 1.1 x DBRVS
/// iterations, and its route crosses fewer ocean views than DBRVS's (the Pacific problem).
std::vector<std::string> checkGlobe(const nlohmann::json& g) {
  std::vector<std::string> failed;
  const double orvs = g.at("orvs"), fcrvs = g.at("fcrvs"), dbrvs = g.at("dbrvs");
  if (orvs < 0 || fcrvs < 0 || dbrvs < 0) {
    failed.push_back("globe: a strategy did not converge (orvs " + std::to_string(orvs) +
                     ", fcrvs " + std::to_string(fcrvs) + ", dbrvs " + std::to_string(dbrvs) + ")");
    return failed;
  }
  if (orvs > 0.6 * fcrvs) failed.push_back("globe: orvs > 0.6 x fcrvs iterations");
  if (orvs > 1.1 * dbrvs) failed.push_back("globe: orvs > 1.1 x dbrvs iterations");
  if (g.at("detail").at("orvs").at("sparse_views").get<int>() >=
      g.at("detail").at("dbrvs").at("sparse_views").get<int>())
    failed.push_back("globe: the orvs route crosses as many ocean views as dbrvs's");
  return failed;
}

}  // namespace

nlohmann::json runViewGraphBench(const ViewGraphBenchOptions& o) {
  nlohmann::json out;
  addProvenance(out);
  out["opencv_threads"] = 1;  // the MLP's training is pinned to one thread (cost_model.cpp)
  const auto has = [&o](const char* part) {
    return std::find(o.parts.begin(), o.parts.end(), part) != o.parts.end();
  };
  if (has("manipulation")) {
    ManipulationBenchOptions m;
    m.seed = o.seed;
    m.starts = o.manipulationStarts;
    m.progress = o.progress;
    out["mobile_manipulation"] = runMobileManipulationBench(m);
  }
  if (has("pose")) {
    PoseBenchOptions pose;
    pose.seed = o.seed;
    pose.progress = o.progress;
    out["pose"] = runPoseEstimationBench(pose);
  }
  if (has("pose_rendered")) {
    RenderedPoseSettings rendered;
    rendered.seed = o.seed;
    rendered.kind = o.poseFeatures;
    rendered.progress = o.progress;
    out["pose_rendered"] = runRenderedPoseBench(o.textureDir, rendered);
  }
  if (has("scenes_rendered")) {
    // Each scene on its own: one that cannot start (no renderer, a missing photo) is named in
    // `error` and the other still runs.
    nlohmann::json& r = out["scenes_rendered"];
    const auto failedScene = [&r](const char* name, const std::exception& e) {
      r.erase(name);
      r["error"] = r.contains("error") ? r["error"].get<std::string>() + "; " + e.what()
                                       : std::string(e.what());
    };
    const auto rendered = [&](const char* name, const auto& scenario) {
      try {
        runScene(scenario(), o, r[name]);
      } catch (const std::exception& e) {
        failedScene(name, e);
      }
    };
    const auto seeded = [&o](auto settings) {
      settings.seed = o.seed;
      return settings;
    };
    rendered("globe",
             [&] { return renderedGlobeScenario(o.textureDir, seeded(RenderedGlobeSettings{})); });
    rendered("cylinder", [&] {
      return renderedCylinderScenario(o.textureDir, seeded(RenderedCylinderSettings{}));
    });
    rendered("cuboid", [&] {
      return renderedCuboidScenario(o.textureDir, seeded(RenderedCuboidSettings{}));
    });
  }
  if (!has("scenes")) return out;
  runScene(cylinderScenario(o.seed), o, out["scenes"]["cylinder"]);
  runScene(cuboidScenario(o.seed), o, out["scenes"]["cuboid"]);
  const auto scenario = globeScenario(o.seed);
  const SceneRun globe = runScene(scenario, o, out["scenes"]["globe"]);
  const auto& training = globe.training;
  const auto& graph = globe.graph;
  const auto& plan = globe.plan;
  out["cost_model"] = out["scenes"]["globe"]["cost_model"];
  out["ms_per_switch_eval"] = out["scenes"]["globe"]["detail"]["orvs"]["ms_per_switch_eval"];
  // Limit cycles: seeded starts around the start pose, with and without hysteresis.
  nlohmann::json& cycles = out["limit_cycles"];
  for (const bool hysteresis : {true, false}) {
    int worst = 0, cycling = 0, converged = 0;
    for (int k = 0; k < o.cycleStarts; ++k) {
      if (o.progress)
        o.progress(hysteresis ? "limit cycles" : "limit cycles, no hysteresis", k, o.cycleStarts);
      std::mt19937_64 rng(o.seed * 1000 + std::uint64_t(k));
      std::uniform_real_distribution<double> dLat(-4, 4), dLon(-25, 25), dRoll(-5, 5);
      ViewGraphScenario start = scenario;
      start.start = sim::globeCamera(80 + dLat(rng), 180 + dLon(rng), 0.45, dRoll(rng));
      GlobalServoSettings s;
      s.switching.hysteresis = hysteresis;
      s.seed = o.seed * 1000 + std::uint64_t(k);
      const auto r = runGlobalServo(start, graph, plan, training.withCriteria, s);
      worst = std::max(worst, r.maxEntries);
      cycling += r.maxEntries > 2 ? 1 : 0;
      converged += r.converged ? 1 : 0;
    }
    nlohmann::json& c = cycles[hysteresis ? "with_hysteresis" : "without_hysteresis"];
    c["starts"] = o.cycleStarts;
    c["converged"] = converged;
    c["max_entries"] = worst;
    c["runs_reentering_a_view_twice"] = cycling;
  }
  return out;
}

std::vector<std::string> checkViewGraphBench(const nlohmann::json& out) {
  std::vector<std::string> failed;
  if (out.contains("mobile_manipulation"))
    for (const auto& miss : checkMobileManipulation(out.at("mobile_manipulation")))
      failed.push_back(miss);
  if (out.contains("pose"))
    for (const auto& miss : checkPose(out.at("pose"))) failed.push_back("pose: " + miss);
  if (out.contains("pose_rendered"))
    for (const auto& miss : checkRenderedPose(out.at("pose_rendered"))) failed.push_back(miss);
  if (out.contains("scenes_rendered")) {
    const auto& r = out.at("scenes_rendered");
    if (r.contains("error"))
      failed.push_back("scenes_rendered: " + r.at("error").get<std::string>());
    if (r.contains("globe"))
      for (const auto& miss : checkGlobe(r.at("globe"))) failed.push_back("rendered " + miss);
    if (r.contains("cylinder"))
      for (const auto& miss : checkCylinder(r.at("cylinder"))) failed.push_back("rendered " + miss);
    if (r.contains("cuboid"))
      for (const auto& miss : checkCuboid(r.at("cuboid"))) failed.push_back("rendered " + miss);
  }
  if (!out.contains("scenes")) return failed;
  for (const auto& miss : checkGlobe(out.at("scenes").at("globe"))) failed.push_back(miss);
  const auto& c = out.at("cost_model");
  if (c.at("r_with_criteria").get<double>() < 0.96)
    failed.push_back("cost model: held-out correlation with criteria < 0.96");
  if (c.at("r_with_criteria").get<double>() - c.at("r_without_criteria").get<double>() < 0.1)
    failed.push_back("cost model: without criteria not at least 0.1 lower");
  const auto& lc = out.at("limit_cycles");
  if (lc.at("with_hysteresis").at("max_entries").get<int>() > 2)
    failed.push_back("limit cycles: a view re-entered more than once with hysteresis");
  if (lc.at("without_hysteresis").at("runs_reentering_a_view_twice").get<int>() == 0)
    failed.push_back("limit cycles: no cycling without hysteresis (the negative control)");
  for (const auto& miss : checkCylinder(out.at("scenes").at("cylinder"))) failed.push_back(miss);
  for (const auto& miss : checkCuboid(out.at("scenes").at("cuboid"))) failed.push_back(miss);
  return failed;
}

}  // namespace visnav::bench
