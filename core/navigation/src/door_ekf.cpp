#include "visnav/navigation/door_ekf.h"

#include <Eigen/Dense>
#include <cmath>

namespace visnav::navigation {

namespace {

using geometry::RobotPose;
using geometry::wrapAngle;
using Vec7 = Eigen::Matrix<double, 7, 1>;

/// Heading direction (sin phi, cos phi) of a floor angle phi (docs/frames.md).
Eigen::Vector2d forwardOf(double phi) {
  return {std::sin(phi), std::cos(phi)};
}
/// Left direction (cos phi, -sin phi).
Eigen::Vector2d leftOf(double phi) {
  return {std::cos(phi), -std::sin(phi)};
}

/// Relative motion from a to b in a's robot frame: forward, left, turn.
Eigen::Vector3d relativeMotion(const RobotPose& a, const RobotPose& b) {
  const Eigen::Vector2d d(b.x - a.x, b.z - a.z);
  return {d.dot(forwardOf(a.theta)), d.dot(leftOf(a.theta)), wrapAngle(b.theta - a.theta)};
}

RobotPose compose(const RobotPose& a, const Eigen::Vector3d& u) {
  const Eigen::Vector2d p =
      Eigen::Vector2d(a.x, a.z) + u[0] * forwardOf(a.theta) + u[1] * leftOf(a.theta);
  return {p.x(), p.y(), wrapAngle(a.theta + u[2])};
}

double azimuthOf(const Eigen::Vector2d& point, const RobotPose& r) {
  const Eigen::Vector2d v = point - Eigen::Vector2d(r.x, r.z);
  return std::atan2(v.dot(leftOf(r.theta)), v.dot(forwardOf(r.theta)));
}

/// Intersection of rays p + t (sin phi, cos phi), t > 0; nullopt if (nearly) parallel or behind.
std::optional<Eigen::Vector2d> intersect(const Eigen::Vector2d& pa, double phiA,
                                         const Eigen::Vector2d& pb, double phiB) {
  Eigen::Matrix2d m;
  m.col(0) = forwardOf(phiA);
  m.col(1) = -forwardOf(phiB);
  if (std::abs(m.determinant()) < 1e-9) return std::nullopt;
  const Eigen::Vector2d t = m.inverse() * (pb - pa);
  if (t[0] <= 0.0 || t[1] <= 0.0) return std::nullopt;
  return pa + t[0] * forwardOf(phiA);
}

/// Door state [x, z, theta, w] at pose b = a (+) (u5, u6, u7) from the post azimuths seen at a
/// (u0 left, u1 right) and at b (u2, u3): triangulation of both posts.
std::optional<Eigen::Vector4d> triangulate(const RobotPose& a, const Vec7& u) {
  const RobotPose b = compose(a, u.tail<3>());
  const Eigen::Vector2d pa(a.x, a.z), pb(b.x, b.z);
  const auto left = intersect(pa, a.theta + u[0], pb, b.theta + u[2]);
  const auto right = intersect(pa, a.theta + u[1], pb, b.theta + u[3]);
  if (!left || !right) return std::nullopt;
  const double w = (*left - *right).norm();
  if (w < 1e-3) return std::nullopt;
  const Eigen::Vector2d xD = (*left - *right) / w, c = 0.5 * (*left + *right);
  const double phiD = std::atan2(-xD.y(), xD.x());
  const Eigen::Vector2d rel = pb - c;
  return Eigen::Vector4d(rel.dot(leftOf(phiD)), rel.dot(forwardOf(phiD)), wrapAngle(b.theta - phiD),
                         w);
}

Eigen::Vector2d measure(const Eigen::Vector4d& s) {
  const auto z = predictDoorBearings({s[0], s[1], s[2]}, s[3]);
  return {z.left, z.right};
}

}  // namespace

DoorBearings predictDoorBearings(const RobotPose& robotInDoor, double width) {
  return {azimuthOf({0.5 * width, 0.0}, robotInDoor), azimuthOf({-0.5 * width, 0.0}, robotInDoor)};
}

DoorEkf::DoorEkf(DoorEkfOptions options) : o_(options) {}

void DoorEkf::reset() {
  *this = DoorEkf(o_);
}

bool DoorEkf::step(const RobotPose& odometry, const std::optional<DoorBearings>& detection) {
  rejection_.clear();
  if (!initialised_) {
    if (!detection) return true;
    if (!first_) {
      first_.emplace(odometry, *detection);
      rejection_ = "one detection so far: a second one from another viewpoint is needed";
      return false;
    }
    if (initialise(odometry, *detection)) return true;
    return false;
  }
  predict(odometry);
  if (!detection) return true;
  return update(*detection);
}

bool DoorEkf::initialise(const RobotPose& odometry, const DoorBearings& z) {
  const auto& [a, za] = *first_;
  Vec7 u;
  u << za.left, za.right, z.left, z.right, relativeMotion(a, odometry);
  const double parallax =
      std::min(std::abs(wrapAngle(a.theta + za.left - odometry.theta - z.left)),
               std::abs(wrapAngle(a.theta + za.right - odometry.theta - z.right)));
  const auto s = triangulate(a, u);
  if (parallax < o_.minParallax || !s) {
    rejection_ = "no triangulation yet: parallax " + std::to_string(parallax) + " rad (need " +
                 std::to_string(o_.minParallax) + ")";
    // Keep the older detection: the baseline only grows while the robot moves on.
    return false;
  }
  if ((*s)[3] < o_.minWidth || (*s)[3] > o_.maxWidth) {
    rejection_ = "triangulated width " + std::to_string((*s)[3]) + " m is no door";
    first_.emplace(odometry, z);  // start again from this viewpoint
    return false;
  }
  // Covariance by first-order propagation of the bearing and odometry noise through the
  // triangulation (numerical Jacobian).
  Eigen::Matrix<double, 4, 7> j;
  for (int i = 0; i < 7; ++i) {
    const double h = 1e-6;
    Vec7 up = u, um = u;
    up[i] += h;
    um[i] -= h;
    const auto sp = triangulate(a, up), sm = triangulate(a, um);
    if (!sp || !sm) {
      rejection_ = "triangulation is degenerate at these two viewpoints";
      return false;
    }
    Eigen::Vector4d d = *sp - *sm;
    d[2] = wrapAngle(d[2]);
    j.col(i) = d / (2 * h);
  }
  const double dist = u.segment<2>(4).norm();
  Vec7 sigma;
  const double st = o_.translationSigmaPerM * dist + 1e-4;
  sigma << o_.bearingSigma, o_.bearingSigma, o_.bearingSigma, o_.bearingSigma, st, st,
      o_.rotationSigmaPerRad * std::abs(u[6]) + o_.rotationSigmaPerM * dist + 1e-4;
  const Eigen::Matrix<double, 7, 7> sig = sigma.array().square().matrix().asDiagonal();
  s_ = *s;
  p_ = j * sig * j.transpose() + Eigen::Matrix4d::Identity() * 1e-8;
  lastOdometry_ = odometry;
  initialised_ = true;
  first_.reset();
  return true;
}

void DoorEkf::predict(const RobotPose& odometry) {
  // Odometry motion model: s' = s (+) u, u the odometry increment in the robot frame.
  const Eigen::Vector3d u = relativeMotion(lastOdometry_, odometry);
  lastOdometry_ = odometry;
  const double th = s_[2];
  Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
  f(0, 2) = u[0] * std::cos(th) - u[1] * std::sin(th);
  f(1, 2) = -u[0] * std::sin(th) - u[1] * std::cos(th);
  Eigen::Matrix<double, 4, 3> g = Eigen::Matrix<double, 4, 3>::Zero();
  g(0, 0) = std::sin(th);
  g(0, 1) = std::cos(th);
  g(1, 0) = std::cos(th);
  g(1, 1) = -std::sin(th);
  g(2, 2) = 1.0;
  const double dist = u.head<2>().norm();
  const double st = o_.translationSigmaPerM * dist + 1e-5;
  const double sr = o_.rotationSigmaPerRad * std::abs(u[2]) + o_.rotationSigmaPerM * dist + 1e-5;
  const Eigen::Vector3d q(st * st, st * st, sr * sr);
  const RobotPose next = compose({s_[0], s_[1], s_[2]}, u);
  s_ << next.x, next.z, next.theta, s_[3];
  p_ = f * p_ * f.transpose() + g * q.asDiagonal() * g.transpose();
  p_(3, 3) += 1e-8;  // the width is constant; a tiny random walk keeps P positive definite
}

bool DoorEkf::update(const DoorBearings& z) {
  // Iterated EKF update (Gauss-Newton on the measurement): bearing-only geometry is strongly
  // non-linear right after the triangulation, where a single linearisation overshoots.
  const auto jacobian = [](const Eigen::Vector4d& s) {
    Eigen::Matrix<double, 2, 4> h;
    for (int i = 0; i < 4; ++i) {
      const double d = 1e-6;
      Eigen::Vector4d sp = s, sm = s;
      sp[i] += d;
      sm[i] -= d;
      const Eigen::Vector2d dz = measure(sp) - measure(sm);
      h.col(i) << wrapAngle(dz[0]) / (2 * d), wrapAngle(dz[1]) / (2 * d);
    }
    return h;
  };
  const auto innovation = [&](const Eigen::Vector4d& s) {
    const Eigen::Vector2d zp = measure(s);
    return Eigen::Vector2d(wrapAngle(z.left - zp[0]), wrapAngle(z.right - zp[1]));
  };
  const Eigen::Matrix2d r = Eigen::Matrix2d::Identity() * o_.bearingSigma * o_.bearingSigma;
  Eigen::Matrix<double, 2, 4> h = jacobian(s_);
  {
    const Eigen::Vector2d y = innovation(s_);
    const Eigen::Matrix2d s = h * p_ * h.transpose() + r;
    nis_ = y.dot(s.ldlt().solve(y));
  }
  if (nis_ > o_.innovationGate) {
    ++rejected_;
    rejection_ = "innovation gate: NIS " + std::to_string(nis_);
    return false;
  }
  Eigen::Vector4d si = s_;
  Eigen::Matrix<double, 4, 2> k;
  for (int it = 0; it < 5; ++it) {
    h = jacobian(si);
    k = p_ * h.transpose() * (h * p_ * h.transpose() + r).inverse();
    Eigen::Vector4d dx = s_ - si;
    dx[2] = wrapAngle(dx[2]);
    const Eigen::Vector4d next = s_ + k * (innovation(si) - h * dx);
    const double change = (next - si).norm();
    si = next;
    si[2] = wrapAngle(si[2]);
    if (change < 1e-6) break;
  }
  s_ = si;
  const Eigen::Matrix4d ikh = Eigen::Matrix4d::Identity() - k * h;
  p_ = ikh * p_ * ikh.transpose() + k * r * k.transpose();  // Joseph form
  ++updates_;
  return true;
}

std::optional<DoorEstimate> DoorEkf::estimate() const {
  if (!initialised_) return std::nullopt;
  DoorEstimate e;
  e.robotInDoor = {s_[0], s_[1], s_[2]};
  e.width = s_[3];
  e.covariance = p_;
  const double phiD = wrapAngle(lastOdometry_.theta - s_[2]);
  e.centreInOdometry = Eigen::Vector2d(lastOdometry_.x, lastOdometry_.z) - s_[0] * leftOf(phiD) -
                       s_[1] * forwardOf(phiD);
  e.normalInOdometry = forwardOf(phiD);
  return e;
}

}  // namespace visnav::navigation
