#include "visnav/tuning/surrogate.h"

#include <Eigen/QR>
#include <algorithm>
#include <numeric>

namespace visnav::tuning {

Eigen::VectorXd LocalQuadraticSurrogate::whiten(const Eigen::VectorXd& x) const {
  return whitening_ * (x - mean_);
}

Eigen::VectorXd LocalQuadraticSurrogate::features(const Eigen::VectorXd& u) const {
  const int n = int(u.size());
  const int p = kind_ == Kind::Linear     ? 1 + n
                : kind_ == Kind::Diagonal ? 1 + 2 * n
                                          : 1 + n + n * (n + 1) / 2;
  Eigen::VectorXd phi(p);
  int k = 0;
  phi(k++) = 1.0;
  for (int i = 0; i < n; ++i) phi(k++) = u(i);
  if (kind_ == Kind::Diagonal)
    for (int i = 0; i < n; ++i) phi(k++) = u(i) * u(i);
  if (kind_ == Kind::Full)
    for (int i = 0; i < n; ++i)
      for (int j = i; j < n; ++j) phi(k++) = u(i) * u(j);
  return phi;
}

bool LocalQuadraticSurrogate::fit(const std::vector<Eigen::VectorXd>& x,
                                  const std::vector<double>& f, const Eigen::VectorXd& mean,
                                  double sigma, const Eigen::MatrixXd& b,
                                  const Eigen::VectorXd& d) {
  const int n = int(mean.size());
  kind_ = Kind::None;
  beta_.resize(0);
  mean_ = mean;
  whitening_ = d.cwiseInverse().asDiagonal() * b.transpose() / sigma;
  const int size = int(x.size());
  const int full = 1 + n + n * (n + 1) / 2, diag = 1 + 2 * n, lin = 1 + n;
  int k = 0;
  if (size >= full + n) {
    kind_ = Kind::Full;
    k = std::min(size, 2 * full);
  } else if (size >= diag + n) {
    kind_ = Kind::Diagonal;
    k = std::min(size, 2 * diag);
  } else if (size >= lin + 1) {
    kind_ = Kind::Linear;
    k = size;
  } else {
    return false;
  }
  // the k archive points nearest the mean in the distribution's metric
  std::vector<double> dist(static_cast<std::size_t>(size));
  for (int i = 0; i < size; ++i) dist[std::size_t(i)] = whiten(x[std::size_t(i)]).squaredNorm();
  std::vector<int> idx{};
  idx.resize(std::size_t(size));
  std::iota(idx.begin(), idx.end(), 0);
  std::partial_sort(idx.begin(), idx.begin() + k, idx.end(),
                    [&](int a, int c) { return dist[std::size_t(a)] < dist[std::size_t(c)]; });
  const int p = int(features(Eigen::VectorXd::Zero(n)).size());
  Eigen::MatrixXd a(k, p);
  Eigen::VectorXd y(k);
  for (int r = 0; r < k; ++r) {
    const int i = idx[std::size_t(r)];
    a.row(r) = features(whiten(x[std::size_t(i)])).transpose();
    y(r) = f[std::size_t(i)];
  }
  // a small ridge keeps a badly spread neighbourhood from blowing the model up
  Eigen::MatrixXd ata = a.transpose() * a;
  ata.diagonal().array() += 1e-10 * (1.0 + ata.diagonal().mean());
  beta_ = ata.ldlt().solve(a.transpose() * y);
  if (!beta_.allFinite()) {
    kind_ = Kind::None;
    beta_.resize(0);
    return false;
  }
  return true;
}

double LocalQuadraticSurrogate::predict(const Eigen::VectorXd& x) const {
  if (kind_ == Kind::None) return 0.0;
  return features(whiten(x)).dot(beta_);
}

}  // namespace visnav::tuning
