#pragma once
// The cheap fitness model of the model-assisted CMA-ES (thesis sec. 5.3.1): a local quadratic
// regression on the archive points nearest to the current mean in the metric of the search
// distribution, in its whitened coordinates u = D^-1 B^T (x - m) / sigma. Full quadratic when
// the archive allows it, else a diagonal quadratic, else linear; only the ranking it predicts
// matters.

#include <Eigen/Core>
#include <vector>

namespace visnav::tuning {

class LocalQuadraticSurrogate {
 public:
  /// Fit on the archive (x, f) around mean m with the distribution sigma^2 B D^2 B^T. Returns
  /// false when the archive is too small for even a linear model (ranking is then random).
  bool fit(const std::vector<Eigen::VectorXd>& x, const std::vector<double>& f,
           const Eigen::VectorXd& mean, double sigma, const Eigen::MatrixXd& b,
           const Eigen::VectorXd& d);
  double predict(const Eigen::VectorXd& x) const;
  /// Number of model coefficients of the fitted model (0 before fit).
  int coefficients() const { return int(beta_.size()); }

 private:
  Eigen::VectorXd features(const Eigen::VectorXd& u) const;
  Eigen::VectorXd whiten(const Eigen::VectorXd& x) const;

  enum class Kind { None, Linear, Diagonal, Full } kind_ = Kind::None;
  Eigen::VectorXd mean_, beta_;
  Eigen::MatrixXd whitening_;
};

}  // namespace visnav::tuning
