#include "visnav/viewgraph/radius_curve.h"

#include <Eigen/Dense>

#include "visnav/viewgraph/viewgraph_error.h"

namespace visnav::viewgraph {

RadiusCurve::RadiusCurve(RadiusModel model, const std::vector<double>& radii)
    : exponential_(model == RadiusModel::Exponential),
      degree_(model == RadiusModel::InverseQuadratic && radii.size() >= 3 ? 2 : 1) {
  if (radii.size() < 2)
    throw ViewGraphError("an angle's curve over the radius needs at least two radii");
  Eigen::MatrixXd design(Eigen::Index(radii.size()), degree_ + 1);
  for (std::size_t k = 0; k < radii.size(); ++k)
    design.row(Eigen::Index(k)) = powers(radii[k]).head(degree_ + 1);
  solve_ = (design.transpose() * design).ldlt().solve(design.transpose());
}

Eigen::RowVector3d RadiusCurve::powers(double r) const {
  const double x = exponential_ ? r : 1.0 / r;
  return {1.0, x, degree_ == 2 ? x * x : 0.0};
}

Eigen::Matrix3d RadiusCurve::fit(const std::vector<Eigen::Vector3d>& angles) const {
  Eigen::MatrixXd y(solve_.cols(), 3);
  for (Eigen::Index k = 0; k < y.rows(); ++k) {
    const Eigen::Vector3d& a = angles[std::size_t(k)];
    y.row(k) = exponential_ ? Eigen::RowVector3d(a.array().log().matrix()) : a.transpose();
  }
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  c.topRows(degree_ + 1) = solve_ * y;
  return c;
}

Eigen::Vector3d RadiusCurve::at(const Eigen::Matrix3d& coefficients,
                                const Eigen::RowVector3d& powers) const {
  const Eigen::Vector3d v = (powers * coefficients).transpose();
  return exponential_ ? Eigen::Vector3d(v.array().exp().matrix()) : v;
}

}  // namespace visnav::viewgraph
