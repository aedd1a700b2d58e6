#include "visnav/viewgraph/view_interpolation.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace visnav::viewgraph {

namespace {

/// Triangle t's angles in the current view less the model's at x (eq. 6.9 / 6.12).
template <class Model>
Eigen::Vector3d residual(const Eigen::Vector3d& current, const Model& model, std::size_t t,
                         const Eigen::Vector2d& x) {
  const Eigen::Vector3d b1 = model(t, 0);
  return current - b1 - x(0) * (model(t, 1) - b1) - x(1) * (model(t, 2) - b1);
}

/// min over x of sum_t w_t |A_q,t - (B1 + x_0 (B2 - B1) + x_1 (B3 - B1))|^2 (eq. 6.9 / 6.12 with
/// lambda = (1 - x_0 - x_1, x_0, x_1)); `model(t, j)` gives neighbour j's angles of triangle t.
template <class Model>
std::pair<Eigen::Vector2d, double> solveLambda(const std::vector<Eigen::Vector3d>& current,
                                               const std::vector<double>& w, const Model& model) {
  Eigen::Matrix2d n = Eigen::Matrix2d::Zero();
  Eigen::Vector2d g = Eigen::Vector2d::Zero();
  for (std::size_t t = 0; t < current.size(); ++t) {
    const Eigen::Vector3d b1 = model(t, 0);
    Eigen::Matrix<double, 3, 2> m;
    m << model(t, 1) - b1, model(t, 2) - b1;
    n += w[t] * m.transpose() * m;
    g += w[t] * m.transpose() * (current[t] - b1);
  }
  const Eigen::Vector2d x = n.ldlt().solve(g);
  double cost = 0.0;
  for (std::size_t t = 0; t < current.size(); ++t)
    cost += w[t] * residual(current[t], model, t, x).squaredNorm();
  return {x, x.allFinite() ? cost : std::numeric_limits<double>::infinity()};
}

/// The information of the fit (x, r) of eq. 6.12: the weighted least-squares normal matrix
/// J^T W J over (x_0, x_1, r) and sigma^2 from the weighted residuals with two independent angles
/// per triangle (they sum to 180 deg) less the three unknowns. Its covariance is
/// sigma^2 (J^T W J)^-1.
struct FitInformation {
  Eigen::Matrix3d fisher = Eigen::Matrix3d::Zero();
  double sigma2 = std::numeric_limits<double>::infinity();
  /// The radius's standard error, m (infinite when the fit has no spare degree of freedom).
  double radiusStdError() const {
    const double v = sigma2 * fisher.inverse()(2, 2);
    return v > 0 && std::isfinite(v) ? std::sqrt(v) : std::numeric_limits<double>::infinity();
  }
  /// The covariance of (x_0, x_1): with the radius fitted too (its marginal), or with the
  /// radius fixed from elsewhere with standard error `fixedRadiusStdError` (conditional on it,
  /// plus the radius's error carried through dx/dr = -F_xx^-1 F_xr).
  Eigen::Matrix2d lambdaCovariance(double fixedRadiusStdError = -1.0) const {
    if (!std::isfinite(sigma2))
      return Eigen::Matrix2d::Constant(std::numeric_limits<double>::infinity());
    if (fixedRadiusStdError < 0) return sigma2 * fisher.inverse().topLeftCorner<2, 2>();
    const Eigen::Matrix2d fxx = fisher.topLeftCorner<2, 2>();
    const Eigen::Vector2d dxdr = -fxx.ldlt().solve(fisher.topRightCorner<2, 1>());
    return sigma2 * fxx.inverse() +
           dxdr * dxdr.transpose() * fixedRadiusStdError * fixedRadiusStdError;
  }
};

template <class ModelAt>
FitInformation fitInformation(const std::vector<Eigen::Vector3d>& current,
                              const std::vector<double>& w, const ModelAt& modelAt,
                              const Eigen::Vector2d& x, double r) {
  constexpr double h = 1e-4;  // m, central differences of the angle curves
  const auto at = modelAt(r), up = modelAt(r + h), down = modelAt(r - h);
  FitInformation out;
  double weighted = 0.0, squares = 0.0;
  for (std::size_t t = 0; t < current.size(); ++t) {
    const auto dr = [&](int j) -> Eigen::Vector3d { return (up(t, j) - down(t, j)) / (2 * h); };
    Eigen::Matrix3d jac;
    jac.col(0) = at(t, 1) - at(t, 0);
    jac.col(1) = at(t, 2) - at(t, 0);
    jac.col(2) = dr(0) + x(0) * (dr(1) - dr(0)) + x(1) * (dr(2) - dr(0));
    out.fisher += w[t] * jac.transpose() * jac;
    squares += w[t] * residual(current[t], at, t, x).squaredNorm();
    weighted += w[t];
  }
  const double dof = 2.0 * double(current.size()) - 3.0;
  if (dof > 0 && weighted > 0) out.sigma2 = squares / dof;
  return out;
}

Eigen::Vector3d lambdaOf(const Eigen::Vector2d& x) {
  return {1.0 - x(0) - x(1), x(0), x(1)};
}

}  // namespace

TriangleAngles triangleAngles(const ViewImage& current, const std::vector<const ViewImage*>& refs,
                              const std::vector<const std::vector<vision::FeatureMatch>*>& matches,
                              const TriangleSettings& settings) {
  const int n = int(current.features.size());
  std::vector<std::vector<int>> train(refs.size(), std::vector<int>(std::size_t(n), -1));
  for (std::size_t r = 0; r < refs.size(); ++r)
    for (const auto& m : *matches[r])
      if (m.query >= 0 && m.query < n && m.train >= 0 && m.train < int(refs[r]->features.size()))
        train[r][std::size_t(m.query)] = m.train;
  std::vector<int> common;
  for (int q = 0; q < n; ++q)
    if (std::all_of(train.begin(), train.end(),
                    [q](const auto& t) { return t[std::size_t(q)] >= 0; }))
      common.push_back(q);
  std::vector<cv::Point2f> points;
  for (const int q : common) points.push_back(current.features.features[std::size_t(q)].point());
  TriangleAngles out;
  out.reference.resize(refs.size());
  for (const auto& tri : equilateralTriangles(points, settings)) {
    const Eigen::Vector3d aq = interiorAngles(
        points[std::size_t(tri[0])], points[std::size_t(tri[1])], points[std::size_t(tri[2])]);
    std::vector<Eigen::Vector3d> ar(refs.size());
    bool finite = aq.allFinite();
    for (std::size_t r = 0; r < refs.size() && finite; ++r) {
      const auto p = [&](int k) {
        const int q = common[std::size_t(tri[std::size_t(k)])];
        return refs[r]->features.features[std::size_t(train[r][std::size_t(q)])].point();
      };
      ar[r] = interiorAngles(p(0), p(1), p(2));
      finite = ar[r].allFinite() && ar[r].minCoeff() > 0;
    }
    if (!finite) continue;
    out.current.push_back(aq);
    out.variance.push_back(interiorAngleVariance(
        points[std::size_t(tri[0])], points[std::size_t(tri[1])], points[std::size_t(tri[2])]));
    for (std::size_t r = 0; r < refs.size(); ++r) out.reference[r].push_back(ar[r]);
  }
  return out;
}

InterpolationFit fixedScaleInterpolation(const TriangleAngles& a, const PoseEstimationSettings& s) {
  InterpolationFit fit;
  std::vector<Eigen::VectorXd> samples;
  const std::vector<double> one{1.0};
  for (std::size_t t = 0; t < a.current.size(); ++t) {
    const std::vector<Eigen::Vector3d> current{a.current[t]};
    const auto model = [&](std::size_t, int j) { return a.reference[std::size_t(j)][t]; };
    Eigen::Matrix<double, 3, 2> m;
    m << model(0, 1) - model(0, 0), model(0, 2) - model(0, 0);
    const double change = std::sqrt(std::max(
        0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(m.transpose() * m).eigenvalues()(0)));
    if (!(change >= s.minAngleChangeDeg)) continue;
    const auto [x, cost] = solveLambda(current, one, model);  // eq. 6.9 over three neighbours
    if (!std::isfinite(cost) || lambdaOf(x).minCoeff() < -s.maxExtrapolation) continue;
    samples.emplace_back(x);
  }
  fit.triangles = int(samples.size());
  if (fit.triangles < s.minTriangles) {
    fit.failure = std::to_string(fit.triangles) + " usable feature triangles (need " +
                  std::to_string(s.minTriangles) + ")";
    return fit;
  }
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  std::vector<double> weights(samples.size(), 1.0);
  if (s.robust) {
    auto m = mEstimateLocation(samples, s.mEstimator);  // eq. 6.10, 6.11
    x = m.value;
    weights = std::move(m.weights);
  } else {
    for (const auto& v : samples) x += v;
    x /= double(samples.size());
  }
  // The location's covariance, sum w_i^2 (x_i - x)(x_i - x)^T / (sum w_i)^2 (the M-estimator's
  // sandwich form; the sample mean's covariance when every weight is 1).
  Eigen::Matrix2d spread = Eigen::Matrix2d::Zero();
  double total = 0.0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Eigen::Vector2d d = samples[i] - x;
    spread += weights[i] * weights[i] * d * d.transpose();
    total += weights[i];
  }
  fit.lambdaCovariance = total > 0
                             ? Eigen::Matrix2d(spread / (total * total))
                             : Eigen::Matrix2d::Constant(std::numeric_limits<double>::infinity());
  fit.lambda = lambdaOf(x);
  fit.ok = true;
  return fit;
}

InterpolationFit scaleInvariantInterpolation(const TriangleAngles& a,
                                             const std::vector<double>& radii,
                                             const PoseEstimationSettings& s,
                                             const ScaleRadius* scale) {
  InterpolationFit fit;
  const std::size_t nr = radii.size(), nt = a.current.size();
  fit.triangles = int(nt);
  if (nr < 2) {
    fit.failure = "scale-invariant interpolation needs reference views on at least two radii";
    return fit;
  }
  const int needed = std::max(s.minTriangles, s.minScaleInvariantTriangles);
  if (int(nt) < needed) {
    fit.failure =
        std::to_string(nt) + " usable feature triangles (need " + std::to_string(needed) + ")";
    return fit;
  }
  // Per triangle, neighbour and angle, the angle over the radius (eq. 6.12's model).
  const RadiusCurve curve(s.radiusModel, radii);
  std::vector<std::array<Eigen::Matrix3d, 3>> coef(nt);
  std::vector<Eigen::Vector3d> samples(nr);
  for (std::size_t t = 0; t < nt; ++t)
    for (std::size_t j = 0; j < 3; ++j) {
      for (std::size_t k = 0; k < nr; ++k) samples[k] = a.reference[j * nr + k][t];
      coef[t][j] = curve.fit(samples);
    }
  const auto modelAt = [&](double r) {
    return [&, p = curve.powers(r)](std::size_t t, int j) -> Eigen::Vector3d {
      return curve.at(coef[t][std::size_t(j)], p);
    };
  };
  // The radius grid's model angles, computed once for every reweighting.
  const int steps = std::max(2, s.radiusSteps);
  const double r0 = radii.front(), r1 = radii.back(), dr = (r1 - r0) / steps;
  std::vector<std::vector<std::array<Eigen::Vector3d, 3>>> table(std::size_t(steps + 1));
  for (int k = 0; k <= steps; ++k) {
    const auto model = modelAt(r0 + k * dr);
    table[std::size_t(k)].resize(nt);
    for (std::size_t t = 0; t < nt; ++t)
      for (int j = 0; j < 3; ++j) table[std::size_t(k)][t][std::size_t(j)] = model(t, j);
  }
  // Weighted least squares: each triangle by the inverse variance of its angles, relative to
  // the median triangle's (so sigma_e below stays in degrees of a typical triangle).
  std::vector<double> precision(nt, 1.0);
  if (s.weightByAngleVariance && a.variance.size() == nt) {
    std::vector<double> v = a.variance;
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(nt / 2), v.end());
    const double typical = v[nt / 2];
    for (std::size_t t = 0; t < nt; ++t)
      if (a.variance[t] > 0 && typical > 0) precision[t] = typical / a.variance[t];
  }
  std::vector<double> w = precision, e(nt);
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  double r = 0.5 * (r0 + r1);
  const int iterations = s.robust ? s.mEstimator.maxIterations : 1;
  for (int it = 0; it < iterations; ++it) {
    // eq. 6.12 summed over the triangles with weights w: a scan of r, lambda in closed form.
    int bestK = 0;
    double bestCost = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= steps; ++k) {
      const auto& tab = table[std::size_t(k)];
      const auto cost = solveLambda(a.current, w, [&](std::size_t t, int j) {
                          return tab[t][std::size_t(j)];
                        }).second;
      if (cost < bestCost) bestCost = cost, bestK = k;
    }
    // Golden-section refinement between the neighbouring grid radii.
    double lo = r0 + std::max(0, bestK - 1) * dr, hi = r0 + std::min(steps, bestK + 1) * dr;
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    const auto costAt = [&](double rr) { return solveLambda(a.current, w, modelAt(rr)).second; };
    double c = hi - g * (hi - lo), d = lo + g * (hi - lo), fc = costAt(c), fd = costAt(d);
    for (int i = 0; i < 30; ++i) {
      if (fc < fd) {
        hi = d, d = c, fd = fc, c = hi - g * (hi - lo), fc = costAt(c);
      } else {
        lo = c, c = d, fc = fd, d = lo + g * (hi - lo), fd = costAt(d);
      }
    }
    double rNext = 0.5 * (lo + hi);
    if (bestCost < std::min(fc, fd)) rNext = r0 + bestK * dr;
    const auto model = modelAt(rNext);
    const Eigen::Vector2d xNext = solveLambda(a.current, w, model).first;
    if (!xNext.allFinite()) {
      fit.failure = "the triangles' angles do not change across the neighbours";
      return fit;
    }
    const double step = (xNext - x).norm() + std::abs(rNext - r);
    x = xNext, r = rNext;
    if (!s.robust) break;
    for (std::size_t t = 0; t < nt; ++t)  // residuals scaled to the typical triangle's noise
      e[t] = residual(a.current[t], model, t, x).norm() * std::sqrt(precision[t]);
    const double sigma = s.mEstimator.scale * robustSigma(e, s.mEstimator.minSigma);  // sigma_e
    for (std::size_t t = 0; t < nt; ++t)
      w[t] = precision[t] * gemanMcClureWeight(e[t], sigma);  // eq. 6.11
    if (it > 0 && step < s.mEstimator.tolerance) break;
  }
  const FitInformation information = fitInformation(a.current, w, modelAt, x, r);
  fit.radiusStdError = information.radiusStdError();
  fit.lambdaCovariance = information.lambdaCovariance();
  if (scale && scale->ok && scale->stdError < fit.radiusStdError) {
    const double rs = std::clamp(scale->radius, r0, r1);
    const Eigen::Vector2d xs = solveLambda(a.current, w, modelAt(rs)).first;
    if (xs.allFinite()) {
      x = xs, r = rs;
      fit.radiusStdError = scale->stdError;
      fit.radiusFromScale = true;
      fit.lambdaCovariance =
          fitInformation(a.current, w, modelAt, x, r).lambdaCovariance(scale->stdError);
    }
  }
  fit.lambda = lambdaOf(x);
  fit.radius = r;
  fit.ok = true;
  return fit;
}

}  // namespace visnav::viewgraph
