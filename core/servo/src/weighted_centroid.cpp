#include "visnav/servo/weighted_centroid.h"

#include <Eigen/Dense>
#include <cmath>

namespace visnav::servo {

namespace {

/// Below this weight sum the decoupling constraints leave (almost) nothing of the centroid:
/// normalising would amplify noise without bound.
constexpr double kMinWeightSum = 0.05;

}  // namespace

CentroidWeightResult centroidWeights(const std::vector<double>& a, const std::vector<double>& uv,
                                     CentroidWeights kind, WeightNormalisation normalisation) {
  const std::size_t n = a.size();
  CentroidWeightResult r;
  if (n == 0) return r;
  const double k = 1.0 / double(n);
  r.w.assign(n, k);
  if (kind == CentroidWeights::Conventional) return r;  // eq. 5.8

  const Eigen::Map<const Eigen::VectorXd> av(a.data(), Eigen::Index(n));
  Eigen::VectorXd w;
  if (kind == CentroidWeights::Decoupled4Dof || uv.size() != n) {
    // eq. 5.14: w_i = 1/n - a_i mean(a) / sum a_i^2
    const double ss = av.squaredNorm();
    if (!(ss > 1e-12)) return r;  // all at the centre: the constraint holds already
    w = Eigen::VectorXd::Constant(Eigen::Index(n), k) - av * (av.mean() / ss);
  } else {
    // eq. 5.18/5.19: w = k - l1 a - l2 p, [a'a a'p; p'a p'p] [l1; l2] = [a'k; p'k]
    const Eigen::Map<const Eigen::VectorXd> pv(uv.data(), Eigen::Index(n));
    const Eigen::VectorXd kv = Eigen::VectorXd::Constant(Eigen::Index(n), k);
    Eigen::Matrix2d m;
    m << av.dot(av), av.dot(pv), pv.dot(av), pv.dot(pv);
    const Eigen::Vector2d rhs(av.dot(kv), pv.dot(kv));
    const Eigen::FullPivLU<Eigen::Matrix2d> lu(m);
    if (lu.rank() < 2) {
      // p in the span of a (or zero): only the first constraint is independent.
      return centroidWeights(a, uv, CentroidWeights::Decoupled4Dof, normalisation);
    }
    const Eigen::Vector2d l = lu.solve(rhs);
    w = kv - l(0) * av - l(1) * pv;
  }
  const double sum = w.sum();
  if (!std::isfinite(sum) || sum < kMinWeightSum) {
    r.degenerate = true;
    return r;
  }
  if (normalisation == WeightNormalisation::UnitSum) {
    w /= sum;  // errata eq. 5.16
  } else {
    w *= w.cwiseAbs().mean();  // eq. 5.16 literally
  }
  r.w.assign(w.data(), w.data() + n);
  return r;
}

}  // namespace visnav::servo
