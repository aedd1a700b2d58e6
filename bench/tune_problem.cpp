#include "tune_problem.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>

#include "visnav/servo/generic_moments.h"

namespace visnav::bench {

namespace {

/// The per-iteration errors of the trace (an iteration without errors repeats the last known).
std::vector<std::vector<double>> errorSamples(const sim::ServoEpisodeResult& run) {
  std::vector<std::vector<double>> out;
  std::vector<double> last;
  for (const auto& it : run.trace) {
    if (it.featureErrors.size() >= 6) last = it.featureErrors;
    if (!last.empty()) out.push_back(last);
  }
  return out;
}

double integrate(const std::vector<std::vector<double>>& e, int d, double dt, Quadrature q) {
  double f = 0.0;
  const auto at = [&](std::size_t k) { return e[k][std::size_t(d)]; };
  for (std::size_t k = 0; k < e.size(); ++k) {
    if (q == Quadrature::LeftRectangle || k + 1 == e.size()) {
      f += at(k) * at(k) * dt;  // eq. 5.24, the image's error held for its iteration
    } else {  // eq. 5.24, exact for an error moving linearly from image k to image k+1
      f += dt * (at(k) * at(k) + at(k) * at(k + 1) + at(k + 1) * at(k + 1)) / 3.0;
    }
  }
  return f;
}

}  // namespace

double integratedSquaredError(const sim::ServoEpisodeResult& run, const std::vector<int>& dofs,
                              double dt, Quadrature q) {
  const auto e = errorSamples(run);
  double f = 0.0;
  for (int d : dofs) f += integrate(e, d, dt, q);
  return f;
}

ServoTuningProblem::ServoTuningProblem(ServoScenario s) : scenario_(std::move(s)) {
  scenario_.controller = "moments";
  dofs_ = scenario_.momentDofs == 4
              ? std::vector<int>{servo::kX, servo::kY, servo::kZ, servo::kGamma}
              : std::vector<int>{servo::kX,     servo::kY,    servo::kZ,
                                 servo::kAlpha, servo::kBeta, servo::kGamma};
  if (scenario_.tuning.starts.empty())
    throw std::runtime_error("tuning: the scenario names no tuning starts");
  if (scenario_.tuning.convergencePenalty > 0.0)  // penalty_ is 0 while the raw cost is taken
    penalty_ = scenario_.tuning.convergencePenalty *
               breakdown(scenario_.gains, scenario_.tuning.starts).total;
}

int ServoTuningProblem::dimension() const {
  return int(dofs_.size()) * (scenario_.tuning.tuneKd ? 2 : 1);
}

Eigen::VectorXd ServoTuningProblem::encode(const servo::MomentGains& g) const {
  const int n = int(dofs_.size());
  Eigen::VectorXd x(dimension());
  const double dt = scenario_.episode.dt;
  for (int i = 0; i < n; ++i) {
    const double kp = std::max(1e-6, g.kp[std::size_t(dofs_[std::size_t(i)])]);
    x(i) = std::log(kp);
    if (scenario_.tuning.tuneKd) x(n + i) = g.kd[std::size_t(dofs_[std::size_t(i)])] / (kp * dt);
  }
  return x;
}

servo::MomentGains ServoTuningProblem::decode(const Eigen::VectorXd& x) const {
  servo::MomentGains g = scenario_.gains;  // DOFs not tuned keep the scenario's gains
  const int n = int(dofs_.size());
  const double dt = scenario_.episode.dt;
  for (int i = 0; i < n; ++i) {
    const auto d = std::size_t(dofs_[std::size_t(i)]);
    g.kp[d] = std::exp(std::clamp(x(i), -7.0, 7.0));
    if (scenario_.tuning.tuneKd)
      g.kd[d] = g.kp[d] * dt *
                std::clamp(x(n + i), scenario_.tuning.minDerivativeTime,
                           scenario_.tuning.maxDerivativeTime);
  }
  return g;
}

double ServoTuningProblem::cost(const servo::MomentGains& gains,
                                const std::vector<ServoStart>& starts) const {
  return breakdown(gains, starts).total;
}

CostBreakdown ServoTuningProblem::breakdown(const servo::MomentGains& gains,
                                            const std::vector<ServoStart>& starts) const {
  ServoScenario s = scenario_;
  s.gains = gains;
  s.episode.keepTrace = true;
  s.episode.stopAfterConverged = 0;
  s.episode.maxIterations = std::max(1, int(std::lround(s.tuning.horizon / s.episode.dt)));
  CostBreakdown b;
  b.perDof.assign(dofs_.size(), 0.0);
  const double dt = s.episode.dt, n = double(std::max<std::size_t>(1, starts.size()));
  for (std::size_t i = 0; i < starts.size(); ++i) {
    s.seed = scenario_.seed + 101 * i;  // as cost()
    const auto run = runServoScenario(s, starts[i]);
    if (!run.result.converged) {
      ++b.unconverged;
      b.penalty += penalty_ / n;
    }
    const auto e = errorSamples(run.result);
    const bool linear = quadrature() == Quadrature::PiecewiseLinear;
    for (std::size_t k = 0; k < dofs_.size(); ++k) {
      const double left = integrate(e, dofs_[k], dt, Quadrature::LeftRectangle) / n;
      const double pl = integrate(e, dofs_[k], dt, Quadrature::PiecewiseLinear) / n;
      b.perDof[k] += linear ? pl : left;
      b.total += linear ? pl : left;
      b.leftRectangle += left;
      b.piecewiseLinear += pl;
      if (!e.empty())
        b.firstImage += e[0][std::size_t(dofs_[k])] * e[0][std::size_t(dofs_[k])] * dt /
                        (linear ? 3.0 : 1.0) / n;
    }
  }
  b.total += b.penalty;
  return b;
}

std::vector<sim::ServoEpisodeResult> ServoTuningProblem::oracleRuns(
    const servo::MomentGains& gains, const std::vector<ServoStart>& starts) const {
  ServoScenario s = scenario_;
  s.gains = gains;
  s.episode.keepTrace = false;
  std::vector<sim::ServoEpisodeResult> out;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    s.seed = scenario_.seed + 101 * i;
    out.push_back(runServoScenario(s, starts[i]).result);
  }
  return out;
}

std::vector<ServoStart> ServoTuningProblem::heldOutStarts() const {
  const auto& t = scenario_.tuning;
  std::mt19937_64 rng(t.heldOutSeed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<ServoStart> out;
  for (int i = 0; i < t.heldOut; ++i) {
    ServoStart s;
    for (int k = 0; k < 3; ++k) s.offset(k) = t.heldOutOffset(k) * u(rng);
    for (int k = 0; k < 3; ++k) s.rotationDeg(k) = t.heldOutRotationDeg(k) * u(rng);
    if (scenario_.momentDofs == 4) s.rotationDeg.head<2>().setZero();  // 4 DOF: no tilt
    out.push_back(s);
  }
  return out;
}

void runTuning(const ServoTuningProblem& problem, tuning::CmaEs& es, long budget,
               std::vector<TuningGeneration>& history,
               const std::function<bool(const tuning::CmaEs&, const TuningGeneration&)>& after) {
  while (es.evaluations() < budget) {
    const auto& xs = es.ask();
    std::vector<double> costs;
    for (const auto& x : xs) costs.push_back(problem.cost(x));
    es.tell(costs);
    TuningGeneration g;
    g.generation = es.generation();
    g.evaluations = es.evaluations();
    g.best = es.bestCost();
    g.generationBest = *std::min_element(costs.begin(), costs.end());
    double mean = 0;
    for (double c : costs) mean += c;
    g.generationMean = mean / double(costs.size());
    g.evaluated = int(costs.size());
    g.sigma = es.sigma();
    history.push_back(g);
    if (after && !after(es, g)) break;
  }
}

nlohmann::json gainsJson(const servo::MomentGains& g) {
  return {{"kp", std::vector<double>(g.kp.begin(), g.kp.end())},
          {"kd", std::vector<double>(g.kd.begin(), g.kd.end())}};
}

nlohmann::json historyJson(const std::vector<TuningGeneration>& h) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& g : h)
    a.push_back({{"generation", g.generation},
                 {"evaluations", g.evaluations},
                 {"best", g.best},
                 {"generation_best", g.generationBest},
                 {"generation_mean", g.generationMean},
                 {"evaluated", g.evaluated},
                 {"sigma", g.sigma}});
  return a;
}

std::vector<TuningGeneration> historyFromJson(const nlohmann::json& j) {
  std::vector<TuningGeneration> h;
  for (const auto& e : j) {
    TuningGeneration g;
    g.generation = e.at("generation").get<int>();
    g.evaluations = e.at("evaluations").get<long>();
    g.best = e.at("best").get<double>();
    g.generationBest = e.at("generation_best").get<double>();
    g.generationMean = e.at("generation_mean").get<double>();
    g.evaluated = e.at("evaluated").get<int>();
    g.sigma = e.at("sigma").get<double>();
    h.push_back(g);
  }
  return h;
}

}  // namespace visnav::bench
