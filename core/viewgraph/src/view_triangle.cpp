#include "visnav/viewgraph/view_triangle.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

#include "visnav/viewgraph/interior_angles.h"

namespace visnav::viewgraph {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

Eigen::Vector3d viewDirection(double azimuthDeg, double elevationDeg) {
  const double ce = std::cos(elevationDeg * kDeg);
  return {ce * std::cos(azimuthDeg * kDeg), ce * std::sin(azimuthDeg * kDeg),
          std::sin(elevationDeg * kDeg)};
}

Viewpoint viewpointOf(const Eigen::Vector3d& d) {
  Viewpoint v;
  const double n = d.norm();
  if (!(n > 0)) return v;
  v.azimuthDeg = std::atan2(d.y(), d.x()) / kDeg;
  v.elevationDeg = std::asin(std::clamp(d.z() / n, -1.0, 1.0)) / kDeg;
  return v;
}

double azimuthDifferenceDeg(double a, double b) {
  double d = std::remainder(a - b, 360.0);
  if (d <= -180.0) d += 360.0;
  return d;
}

std::optional<Eigen::Vector3d> barycentric(const ViewTriangle& t, const Eigen::Vector3d& d) {
  Eigen::Matrix3d m;
  m << t[0], t[1], t[2];
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(m);
  if (!lu.isInvertible()) return std::nullopt;
  const Eigen::Vector3d w = lu.solve(d);
  const double sum = w.sum();
  if (!(std::abs(sum) > 1e-12)) return std::nullopt;
  if (sum < 0) return std::nullopt;  // the ray's opposite side
  return Eigen::Vector3d(w / sum);
}

Eigen::Vector3d interpolateDirection(const ViewTriangle& t, const Eigen::Vector3d& lambda) {
  return (lambda(0) * t[0] + lambda(1) * t[1] + lambda(2) * t[2]).normalized();
}

double interpolatedDirectionStdErrorDeg(const ViewTriangle& t, const Eigen::Vector3d& lambda,
                                        const Eigen::Matrix2d& covariance) {
  const Eigen::Vector3d v = lambda(0) * t[0] + lambda(1) * t[1] + lambda(2) * t[2];
  const double length = v.norm();
  if (!(length > 0) || !covariance.allFinite()) return std::numeric_limits<double>::infinity();
  const Eigen::Vector3d u = v / length;
  // d(v / |v|) = (I - u u^T) dv / |v|, dv = (t_2 - t_1) dlambda_2 + (t_3 - t_1) dlambda_3.
  Eigen::Matrix<double, 3, 2> dv;
  dv << t[1] - t[0], t[2] - t[0];
  const Eigen::Matrix<double, 3, 2> j =
      (Eigen::Matrix3d::Identity() - u * u.transpose()) * dv / length;
  const double variance = (j * covariance * j.transpose()).trace();
  return variance >= 0 ? std::sqrt(variance) * 180.0 / std::numbers::pi
                       : std::numeric_limits<double>::infinity();
}

bool insideTriangle(const Eigen::Vector3d& lambda, double tolerance) {
  return lambda.minCoeff() >= -tolerance;
}

Eigen::Vector3d clampToTriangle(const Eigen::Vector3d& lambda) {
  if (insideTriangle(lambda)) return lambda;
  // Closest point on each edge, in the plane lambda_1 + lambda_2 + lambda_3 = 1.
  Eigen::Vector3d best = lambda;
  double bestD = std::numeric_limits<double>::infinity();
  for (int e = 0; e < 3; ++e) {
    const int i = e, j = (e + 1) % 3;
    Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
    a(i) = 1.0, b(j) = 1.0;
    const double s = std::clamp((lambda - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    const Eigen::Vector3d p = a + s * (b - a);
    if ((p - lambda).squaredNorm() < bestD) bestD = (p - lambda).squaredNorm(), best = p;
  }
  return best;
}

double smallestAngleDeg(const ViewTriangle& t) {
  // The triangle's angles in its own plane: project on two axes of that plane.
  const Eigen::Vector3d n = (t[1] - t[0]).cross(t[2] - t[0]);
  if (!(n.norm() > 1e-12)) return 0.0;
  const Eigen::Vector3d ex = (t[1] - t[0]).normalized(), ey = n.normalized().cross(ex);
  const auto p = [&](int i) {
    const Eigen::Vector3d d = t[std::size_t(i)] - t[0];
    return cv::Point2f(float(d.dot(ex)), float(d.dot(ey)));
  };
  return interiorAngles(p(0), p(1), p(2)).minCoeff();
}

std::optional<std::array<int, 3>> enclosingTriangle(const std::vector<Eigen::Vector3d>& dirs,
                                                    const Eigen::Vector3d& direction,
                                                    int candidates, double minAngleDeg) {
  const Eigen::Vector3d d = direction.normalized();
  std::vector<int> order(dirs.size());
  std::iota(order.begin(), order.end(), 0);
  const int k = std::min<int>(candidates, int(dirs.size()));
  std::partial_sort(order.begin(), order.begin() + k, order.end(), [&](int a, int b) {
    return dirs[std::size_t(a)].dot(d) > dirs[std::size_t(b)].dot(d);
  });
  std::optional<std::array<int, 3>> best;
  double bestPerimeter = std::numeric_limits<double>::infinity();
  for (int a = 0; a < k; ++a)
    for (int b = a + 1; b < k; ++b)
      for (int c = b + 1; c < k; ++c) {
        const std::array<int, 3> idx{order[std::size_t(a)], order[std::size_t(b)],
                                     order[std::size_t(c)]};
        const ViewTriangle t{dirs[std::size_t(idx[0])], dirs[std::size_t(idx[1])],
                             dirs[std::size_t(idx[2])]};
        const auto lambda = barycentric(t, d);
        if (!lambda || !insideTriangle(*lambda, 1e-9) || smallestAngleDeg(t) < minAngleDeg)
          continue;
        const double perimeter = std::acos(std::clamp(t[0].dot(t[1]), -1.0, 1.0)) +
                                 std::acos(std::clamp(t[1].dot(t[2]), -1.0, 1.0)) +
                                 std::acos(std::clamp(t[2].dot(t[0]), -1.0, 1.0));
        if (perimeter < bestPerimeter) bestPerimeter = perimeter, best = idx;
      }
  return best;
}

}  // namespace visnav::viewgraph
