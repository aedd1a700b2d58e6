#include "tune_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>

#include "bench_machine.h"
#include "bench_statistics.h"
#include "tune_problem.h"

namespace visnav::bench {

namespace {

using Json = nlohmann::json;

struct OptimiserRun {
  std::vector<TuningGeneration> history;
  Eigen::VectorXd best;
  double bestCost = 0;
  double seconds = 0;
};

OptimiserRun optimise(const ServoTuningProblem& p, tuning::CmaEsSettings s, bool preselection,
                      std::uint64_t seed, long budget) {
  s.seed = seed;
  s.preselection = preselection;
  tuning::CmaEs es(p.encode(p.scenario().gains), s);
  OptimiserRun r;
  const auto t0 = std::chrono::steady_clock::now();
  runTuning(p, es, budget, r.history);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.best = es.best();
  r.bestCost = es.bestCost();
  return r;
}

/// Real evaluations until the best cost first reached `target` (infinity: never).
double evaluationsTo(const std::vector<TuningGeneration>& h, double target) {
  for (const auto& g : h)
    if (g.best <= target) return double(g.evaluations);
  return std::numeric_limits<double>::infinity();
}

Json finiteOr(double x, const char* otherwise) {
  return std::isfinite(x) ? Json(x) : Json(otherwise);
}

Json breakdownJson(const CostBreakdown& b) {
  return {{"total", b.total},
          {"first_image", b.firstImage},
          {"left_rectangle", b.leftRectangle},
          {"unconverged_starts", b.unconverged},
          {"convergence_penalty", b.penalty},
          {"piecewise_linear_integral", b.piecewiseLinear},
          {"per_dof", b.perDof}};
}

Json perStart(const ServoTuningProblem& p, const servo::MomentGains& g,
              const std::vector<ServoStart>& starts, double& mean) {
  Json a = Json::array();
  mean = 0;
  for (const auto& s : starts) {
    const double c = p.cost(g, {s});
    mean += c;
    a.push_back(c);
  }
  mean /= double(std::max<std::size_t>(1, starts.size()));
  return a;
}

}  // namespace

Json runTuneBench(const TuneBenchOptions& o) {
  Json out;
  out["bench"] = "tune";
  addProvenance(out);
  const ServoScenario scenario = loadServoScenario(o.scenario);
  const ServoTuningProblem problem(scenario);
  out["scenario"] = scenario.name;
  out["camera"] = "projected-feature camera, free-flying";
  out["parameters"] = problem.dimension();
  out["budget"] = o.budget;
  out["cost"] = "eq. 5.24: sum over the controlled DOFs of int_0^T Delta f_i^2 dt, T = " +
                std::to_string(scenario.tuning.horizon) + " s, mean over the starts";
  out["quadrature"] = scenario.tuning.piecewiseLinear ? "piecewise_linear" : "left_rectangle";
  out["convergence_penalty_per_start"] = problem.penaltyPerStart();
  const servo::MomentGains hand = scenario.gains;
  const servo::MomentGains frozen{};  // servo::MomentGains defaults
  out["hand_tuned_gains"] = gainsJson(hand);
  out["hand_tuned_is_frozen_default"] = hand.kp == frozen.kp && hand.kd == frozen.kd;
  const double handCost = problem.cost(hand, scenario.tuning.starts);
  out["hand_tuned_cost"] = handCost;

  out["settings"] = {{"sigma0", o.settings.sigma0},
                     {"lambda", o.settings.lambda},
                     {"pool", o.settings.pool},
                     {"min_lambda_e", o.settings.minLambdaE},
                     {"surrogate_target", int(o.settings.surrogateTarget)},
                     {"seeds", o.seeds}};
  Json runs = Json::array();
  double bestCost = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best;
  std::vector<double> plainEvals, assistedEvals, plainBest, assistedBest;
  for (std::uint64_t seed : o.seeds) {
    const auto plain = optimise(problem, o.settings, false, seed, o.budget);
    const auto assisted = optimise(problem, o.settings, true, seed, o.budget);
    const double target = plain.bestCost;
    const double pe = evaluationsTo(plain.history, target);
    const double ae = evaluationsTo(assisted.history, target);
    plainEvals.push_back(pe);
    assistedEvals.push_back(ae);
    plainBest.push_back(plain.bestCost);
    assistedBest.push_back(assisted.bestCost);
    for (const auto* r : {&plain, &assisted})
      if (r->bestCost < bestCost) {
        bestCost = r->bestCost;
        best = r->best;
      }
    std::cerr << "bench tune: seed " << seed << ": plain best " << plain.bestCost << " after " << pe
              << " evaluations; assisted best " << assisted.bestCost << ", reached plain's after "
              << ae << "\n";
    runs.push_back({{"seed", seed},
                    {"plain_best_cost", plain.bestCost},
                    {"plain_evaluations_to_its_best", pe},
                    {"assisted_best_cost", assisted.bestCost},
                    {"assisted_evaluations_to_plain_best", finiteOr(ae, "never")},
                    {"plain_seconds", plain.seconds},
                    {"assisted_seconds", assisted.seconds},
                    {"plain_history", historyJson(plain.history)},
                    {"assisted_history", historyJson(assisted.history)}});
  }
  out["optimiser_runs"] = runs;
  // a run that never reaches the target counts as infinitely many evaluations
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const double pm = median(plainEvals, kNaN), am = median(assistedEvals, kNaN);
  out["plain_evaluations_median"] = finiteOr(pm, "never");
  out["assisted_evaluations_median"] = finiteOr(am, "never");
  out["plain_best_cost_median"] = median(plainBest, kNaN);
  out["assisted_best_cost_median"] = median(assistedBest, kNaN);
  int assistedReached = 0;
  for (double e : assistedEvals) assistedReached += std::isfinite(e) ? 1 : 0;
  out["assisted_reached_plain_best"] = assistedReached;
  out["evaluation_saving"] = std::isfinite(am) && pm > 0 ? 1.0 - am / pm : -1.0;

  const auto tuned = problem.decode(best);
  out["tuned_gains"] = gainsJson(tuned);
  out["tuned_cost"] = bestCost;
  out["cost_ratio_tuning_starts"] = bestCost > 0 ? handCost / bestCost : 0.0;
  // what bounds the ratio: the first image of every start (no gain changes it) and the noise
  // floor (the same gains started at the desired pose, same noise streams)
  const auto handB = problem.breakdown(hand, scenario.tuning.starts);
  const auto tunedB = problem.breakdown(tuned, scenario.tuning.starts);
  const std::vector<ServoStart> atGoal(scenario.tuning.starts.size(), ServoStart{});
  const auto handFloor = problem.breakdown(hand, atGoal);
  const auto tunedFloor = problem.breakdown(tuned, atGoal);
  out["cost_breakdown"] = {
      {"dofs", problem.dofs()},
      {"hand_tuned", breakdownJson(handB)},
      {"tuned", breakdownJson(tunedB)},
      {"hand_tuned_at_desired_pose", breakdownJson(handFloor)},
      {"tuned_at_desired_pose", breakdownJson(tunedFloor)},
      {"ratio_bound_first_image", handB.total / std::max(1e-300, handB.firstImage)},
      {"ratio_piecewise_linear_integral",
       handB.piecewiseLinear / std::max(1e-300, tunedB.piecewiseLinear)},
      {"ratio_left_rectangle", handB.leftRectangle / std::max(1e-300, tunedB.leftRectangle)}};
  std::cerr << "bench tune: hand-tuned " << handCost << " -> tuned " << bestCost << " ("
            << handCost / bestCost << "x); first images " << handB.firstImage
            << ", noise floor hand " << handFloor.total << " tuned " << tunedFloor.total
            << "; plain median " << pm << " vs assisted median " << am << " evaluations\n";
  const auto held = problem.heldOutStarts();
  double hMean = 0, tMean = 0;
  out["held_out"] = {{"starts", held.size()},
                     {"hand_tuned_costs", perStart(problem, hand, held, hMean)},
                     {"tuned_costs", perStart(problem, tuned, held, tMean)}};
  out["held_out"]["hand_tuned_mean"] = hMean;
  out["held_out"]["tuned_mean"] = tMean;
  int notWorse = 0;
  for (std::size_t i = 0; i < held.size(); ++i)
    notWorse += out["held_out"]["tuned_costs"][i].get<double>() <=
                        out["held_out"]["hand_tuned_costs"][i].get<double>()
                    ? 1
                    : 0;
  out["held_out"]["tuned_not_worse_count"] = notWorse;
  for (const auto& [name, gains] : {std::pair{"hand_tuned", hand}, std::pair{"tuned", tuned}}) {
    int converged = 0;
    Json runs = Json::array();
    for (const auto& r : problem.oracleRuns(gains, held)) {
      converged += r.converged ? 1 : 0;
      runs.push_back({{"converged", r.converged},
                      {"iterations", r.iterations},
                      {"residual_mm", r.residualMm},
                      {"residual_deg", r.residualDeg}});
    }
    out["held_out"][std::string(name) + "_converged"] = converged;
    out["held_out"][std::string(name) + "_runs"] = runs;
  }
  return out;
}

std::vector<std::string> checkTuneBench(Json& out) {
  std::vector<std::string> failed;
  Json checks = Json::object();
  const auto check = [&](const std::string& name, bool ok, const std::string& what) {
    checks[name] = ok;
    if (!ok) failed.push_back(name + ": " + what);
  };
  check("hand_tuned_gains_are_the_frozen_defaults", out["hand_tuned_is_frozen_default"].get<bool>(),
        out["hand_tuned_gains"].dump());
  const double ratio = out["cost_ratio_tuning_starts"].get<double>();
  check("tuned_cost_cut_ge_2x", ratio >= 2.0, std::to_string(ratio));
  const auto& h = out["held_out"];
  check("held_out_mean_not_worse",
        h["tuned_mean"].get<double>() <= h["hand_tuned_mean"].get<double>(), h.dump());
  const double saving = out["evaluation_saving"].get<double>();
  check("assisted_median_ge_15pct_fewer_evaluations", saving >= 0.15, std::to_string(saving));
  out["checks"] = checks;
  return failed;
}

}  // namespace visnav::bench
