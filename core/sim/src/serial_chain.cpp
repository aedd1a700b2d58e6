#include "visnav/sim/serial_chain.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace visnav::sim {

namespace {
Eigen::Isometry3d dh(const DhJoint& j, double q) {
  const double th = q + j.offset;
  const double ct = std::cos(th), st = std::sin(th), ca = std::cos(j.alpha), sa = std::sin(j.alpha);
  Eigen::Matrix4d m;
  m << ct, -st * ca, st * sa, j.a * ct,  //
      st, ct * ca, -ct * sa, j.a * st,   //
      0, sa, ca, j.d,                    //
      0, 0, 0, 1;
  Eigen::Isometry3d out;
  out.matrix() = m;
  return out;
}
}  // namespace

SerialChain::SerialChain(std::string name, std::vector<DhJoint> joints,
                         const Eigen::Isometry3d& flangeMtool)
    : name_(std::move(name)), joints_(std::move(joints)), flangeMtool_(flangeMtool) {
  if (joints_.empty()) throw std::invalid_argument("SerialChain '" + name_ + "': no joints");
  for (const auto& j : joints_)
    if (!(j.minAngle < j.maxAngle) || !(j.maxSpeed > 0))
      throw std::invalid_argument("SerialChain '" + name_ + "': joint '" + j.name +
                                  "' has empty limits or a non-positive speed limit");
}

std::vector<Eigen::Isometry3d> SerialChain::linkFrames(const Eigen::VectorXd& q) const {
  if (q.size() != dofs())
    throw std::invalid_argument("SerialChain '" + name_ + "': expected " + std::to_string(dofs()) +
                                " joint angles, got " + std::to_string(q.size()));
  std::vector<Eigen::Isometry3d> frames;
  frames.reserve(joints_.size());
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < dofs(); ++i) {
    t = t * dh(joints_[std::size_t(i)], q(i));
    frames.push_back(t);
  }
  return frames;
}

Eigen::Isometry3d SerialChain::forward(const Eigen::VectorXd& q) const {
  return linkFrames(q).back() * flangeMtool_;
}

Eigen::MatrixXd SerialChain::toolJacobian(const Eigen::VectorXd& q) const {
  const auto frames = linkFrames(q);
  const Eigen::Isometry3d bMt = frames.back() * flangeMtool_;
  const Eigen::Vector3d pt = bMt.translation();
  Eigen::MatrixXd jb(6, dofs());
  for (int i = 0; i < dofs(); ++i) {
    // joint i turns about z of frame i-1 (the base for i = 0)
    const Eigen::Isometry3d prev =
        i == 0 ? Eigen::Isometry3d::Identity() : frames[std::size_t(i - 1)];
    const Eigen::Vector3d z = prev.linear().col(2);
    jb.block<3, 1>(0, i) = z.cross(pt - prev.translation());
    jb.block<3, 1>(3, i) = z;
  }
  // base frame -> tool frame: v_t = R^T v_b, w_t = R^T w_b
  const Eigen::Matrix3d rt = bMt.linear().transpose();
  Eigen::MatrixXd jt(6, dofs());
  jt.topRows<3>() = rt * jb.topRows<3>();
  jt.bottomRows<3>() = rt * jb.bottomRows<3>();
  return jt;
}

bool SerialChain::withinLimits(const Eigen::VectorXd& q, double tol) const {
  for (int i = 0; i < dofs(); ++i)
    if (q(i) < joints_[std::size_t(i)].minAngle - tol ||
        q(i) > joints_[std::size_t(i)].maxAngle + tol)
      return false;
  return true;
}

Eigen::VectorXd SerialChain::clampToLimits(const Eigen::VectorXd& q) const {
  Eigen::VectorXd out = q;
  for (int i = 0; i < dofs(); ++i)
    out(i) = std::clamp(q(i), joints_[std::size_t(i)].minAngle, joints_[std::size_t(i)].maxAngle);
  return out;
}

}  // namespace visnav::sim
