#pragma once
// Gain tuning of the moments controller (thesis sec. 5.3.1) on the projected-feature camera: the
// cost of eq. 5.24, F = sum_i int_0^T Delta f_i^2 dt over the controlled moment errors, averaged
// over the tuning starts of a scenario (four by default), the encoding of the PD gains as a CMA-ES
// search vector, and the generation loop shared by `visnav-cli tune` and `bench tune`.

#include <Eigen/Core>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "servo_bench_scenario.h"
#include "visnav/tuning/cma_es.h"

namespace visnav::bench {

/// How int_0^T e^2 dt is taken from the samples of one image per iteration: PiecewiseLinear (the
/// error moving linearly between images, as under the constant twist of an iteration:
/// dt (e_k^2 + e_k e_k+1 + e_k+1^2) / 3, the continuous integral of eq. 5.24 and the default) or
/// LeftRectangle (each image's error held for its iteration, sum e_k^2 dt; `tuning.quadrature`).
enum class Quadrature { LeftRectangle, PiecewiseLinear };

/// eq. 5.24 of one run: sum over `dofs` of the integrated squared normalised moment error over
/// the trace (an iteration without errors, e.g. no matches, repeats the last known ones).
double integratedSquaredError(const sim::ServoEpisodeResult& run, const std::vector<int>& dofs,
                              double dt, Quadrature q = Quadrature::LeftRectangle);

/// eq. 5.24 of the gains on the starts split up: per controlled DOF, the share of the first image
/// (which no gain can change) and the whole, mean over the starts; total and perDof in the
/// scenario's quadrature, the two quadratures beside.
struct CostBreakdown {
  double total = 0.0;
  /// the part of the first iteration no gain can remove: e_0^2 dt (left rectangle) or
  /// e_0^2 dt / 3 (piecewise linear, reached when e_1 = 0), summed over the DOFs
  double firstImage = 0.0;
  double leftRectangle = 0.0, piecewiseLinear = 0.0;
  std::vector<double> perDof;  ///< in the order of ServoTuningProblem::dofs()
  int unconverged = 0;         ///< starts that miss the oracle convergence rule
  double penalty = 0.0;        ///< in total: unconverged x the penalty per start, / starts
};

class ServoTuningProblem {
 public:
  /// The scenario's moments controller (controller is forced to "moments").
  explicit ServoTuningProblem(ServoScenario scenario);

  /// ln kp of every controlled DOF, then (with kd) kd / (kp dt), the derivative time in
  /// iterations (clamped to the tuning block's derivative_time_range, default [0, 100]).
  int dimension() const;
  Eigen::VectorXd encode(const servo::MomentGains& gains) const;
  servo::MomentGains decode(const Eigen::VectorXd& x) const;

  /// Mean of eq. 5.24 over `starts` (fixed horizon, no early stop; seeded noise per start), plus
  /// penaltyPerStart() for every start that misses the convergence rule (convergence_penalty).
  double cost(const servo::MomentGains& gains, const std::vector<ServoStart>& starts) const;
  double cost(const Eigen::VectorXd& x) const { return cost(decode(x), scenario_.tuning.starts); }
  CostBreakdown breakdown(const servo::MomentGains& gains,
                          const std::vector<ServoStart>& starts) const;
  /// The held-out starts: uniform in the tuning block's box, seeded.
  std::vector<ServoStart> heldOutStarts() const;
  /// Oracle check of one gain set on `starts`: the run of each (converged, residual).
  std::vector<sim::ServoEpisodeResult> oracleRuns(const servo::MomentGains& gains,
                                                  const std::vector<ServoStart>& starts) const;

  const ServoScenario& scenario() const { return scenario_; }
  const std::vector<int>& dofs() const { return dofs_; }
  /// tuning.convergence_penalty x the scenario gains' eq. 5.24 on the tuning starts.
  double penaltyPerStart() const { return penalty_; }
  Quadrature quadrature() const {
    return scenario_.tuning.piecewiseLinear ? Quadrature::PiecewiseLinear
                                            : Quadrature::LeftRectangle;
  }

 private:
  ServoScenario scenario_;
  std::vector<int> dofs_;
  double penalty_ = 0.0;
};

struct TuningGeneration {
  int generation = 0;
  long evaluations = 0;  ///< real cost evaluations so far
  double best = 0.0;     ///< best cost so far
  double generationBest = 0.0, generationMean = 0.0;
  int evaluated = 0;  ///< evaluated in this generation (lambda_e with pre-selection)
  double sigma = 0.0;
};

/// Generations until `budget` real evaluations are spent (the last generation may overshoot by
/// less than lambda); afterGeneration runs after each (state file, progress bar) and may return
/// false to stop.
void runTuning(
    const ServoTuningProblem& problem, tuning::CmaEs& es, long budget,
    std::vector<TuningGeneration>& history,
    const std::function<bool(const tuning::CmaEs&, const TuningGeneration&)>& afterGeneration = {});

nlohmann::json gainsJson(const servo::MomentGains& g);
nlohmann::json historyJson(const std::vector<TuningGeneration>& h);
std::vector<TuningGeneration> historyFromJson(const nlohmann::json& j);

}  // namespace visnav::bench
