#include "visnav/sim/eye_in_hand_arm.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace visnav::sim {

namespace {
Twist6 stack(const servo::CameraTwist& t) {
  Twist6 x;
  x << t.v, t.w;
  return x;
}
servo::CameraTwist unstack(const Twist6& x) {
  return {x.head<3>(), x.tail<3>()};
}
}  // namespace

Eigen::VectorXd dampedLeastSquares(const Eigen::MatrixXd& j, const Twist6& twist,
                                   const ArmSettings& s) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(j, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  const double smin = sv.size() ? sv(sv.size() - 1) : 0.0;
  double lambda2 = 0.0;
  if (smin < s.singularThreshold && s.singularThreshold > 0) {
    const double r = smin / s.singularThreshold;
    lambda2 = (1.0 - r * r) * s.lambdaMax * s.lambdaMax;
  }
  Eigen::VectorXd gain(sv.size());
  for (int i = 0; i < sv.size(); ++i) {
    const double den = sv(i) * sv(i) + lambda2;
    gain(i) = den > 1e-300 ? sv(i) / den : 0.0;
  }
  return svd.matrixV() * gain.asDiagonal() * (svd.matrixU().transpose() * twist);
}

EyeInHandArm::EyeInHandArm(SerialChain chain, const Eigen::Isometry3d& wMb,
                           const Eigen::VectorXd& q, ArmSettings settings)
    : chain_(std::move(chain)), wMb_(wMb), settings_(settings) {
  if (!(settings_.latency >= 0) || !std::isfinite(settings_.latency))
    throw std::invalid_argument("EyeInHandArm: latency must be finite and >= 0");
  setJoints(q);
}

void EyeInHandArm::setJoints(const Eigen::VectorXd& q) {
  if (q.size() != chain_.dofs() || !q.allFinite())
    throw std::invalid_argument("EyeInHandArm '" + chain_.name() + "': expected " +
                                std::to_string(chain_.dofs()) + " finite joint angles");
  if (!chain_.withinLimits(q, 1e-9))
    throw std::invalid_argument("EyeInHandArm '" + chain_.name() + "': joints outside limits");
  q_ = chain_.clampToLimits(q);
  wMc_ = wMb_ * chain_.forward(q_);
  setpoints_.clear();
}

double EyeInHandArm::smallestSingularValue() const {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(chain_.toolJacobian(q_));
  return svd.singularValues()(svd.singularValues().size() - 1);
}

Eigen::VectorXd EyeInHandArm::resolve(const servo::CameraTwist& twist, double dt,
                                      CarrierStep& step) const {
  const int n = chain_.dofs();
  const Twist6 cmd = stack(twist);
  step.commanded = twist;
  const Eigen::MatrixXd j = chain_.toolJacobian(q_);
  Eigen::VectorXd qdot = Eigen::VectorXd::Zero(n);
  std::vector<bool> locked(std::size_t(n), false);
  if (cmd.allFinite() && dt > 0) {
    // Joints that would leave their range within dt are stopped exactly at the limit; the
    // others are re-solved for what remains (at most n rounds).
    for (int round = 0; round <= n; ++round) {
      Twist6 rest = cmd;
      Eigen::MatrixXd jf = j;
      for (int i = 0; i < n; ++i)
        if (locked[std::size_t(i)]) {
          rest -= j.col(i) * qdot(i);
          jf.col(i).setZero();
        }
      const Eigen::VectorXd free = dampedLeastSquares(jf, rest, settings_);
      bool changed = false;
      for (int i = 0; i < n; ++i) {
        if (locked[std::size_t(i)]) continue;
        qdot(i) = free(i);
        const auto& jt = chain_.joints()[std::size_t(i)];
        const double next = q_(i) + qdot(i) * dt;
        if (next > jt.maxAngle || next < jt.minAngle) {
          qdot(i) = ((next > jt.maxAngle ? jt.maxAngle : jt.minAngle) - q_(i)) / dt;
          locked[std::size_t(i)] = true;
          step.jointLimitHit = true;
          changed = true;
        }
      }
      if (!changed) break;
    }
    double ratio = 1.0;
    for (int i = 0; i < n; ++i)
      ratio = std::max(ratio, std::abs(qdot(i)) / chain_.joints()[std::size_t(i)].maxSpeed);
    if (ratio > 1.0 + 1e-12) {
      qdot /= ratio;
      step.speedLimitHit = true;
    }
  }
  const Twist6 done = j * qdot;
  step.executable = unstack(done);
  step.nonExecutable = cmd.allFinite() ? Twist6(cmd - done) : Twist6::Zero();
  step.nonExecutableLinear = step.nonExecutable.head<3>().norm();
  step.nonExecutableAngular = step.nonExecutable.tail<3>().norm();
  step.nonExecutableAxes = nonExecutableAxes(cmd, step.nonExecutable);
  return qdot;
}

CarrierStep EyeInHandArm::apply(const servo::CameraTwist& twist, double dt) {
  CarrierStep step;
  if (!(dt > 0) || !std::isfinite(dt)) return step;
  setpoints_.push_front(resolve(twist, dt, step));
  // The setpoint active at time s of this step [0, dt) is the one commanded at or before
  // s - latency: index k = n + 1 for s < f dt, k = n after (latency = (n + f) dt).
  const double delay = settings_.latency / dt;
  const int whole = int(std::floor(delay));
  const double frac = delay - whole;
  const auto setpoint = [&](int k) -> Eigen::VectorXd {
    return k < int(setpoints_.size()) ? setpoints_[std::size_t(k)]
                                      : Eigen::VectorXd::Zero(chain_.dofs());
  };
  Eigen::VectorXd q = q_ + setpoint(whole + 1) * (frac * dt) + setpoint(whole) * ((1 - frac) * dt);
  // the joint controller never leaves the range (a delayed setpoint may point past a limit)
  const Eigen::VectorXd clamped = chain_.clampToLimits(q);
  if ((clamped - q).cwiseAbs().maxCoeff() > 0.0) step.jointLimitHit = true;
  q_ = clamped;
  while (int(setpoints_.size()) > whole + 2) setpoints_.pop_back();
  wMc_ = wMb_ * chain_.forward(q_);
  return step;
}

TaskSpaceError EyeInHandArm::moveTowards(const Eigen::Isometry3d& target, int iterations) {
  ArmSettings ik = settings_;
  ik.lambdaMax = std::max(0.02, settings_.lambdaMax);
  ik.singularThreshold = std::max(0.08, settings_.singularThreshold);
  for (int it = 0; it < iterations; ++it) {
    const Eigen::Isometry3d cMt = wMc_.inverse() * target;  // error in the camera frame
    const Eigen::AngleAxisd aa(cMt.linear());
    Twist6 e;
    e << cMt.translation(), aa.angle() * aa.axis();
    if (e.head<3>().norm() < 1e-7 && e.tail<3>().norm() < 1e-7) break;
    Eigen::VectorXd dq = dampedLeastSquares(chain_.toolJacobian(q_), e, ik);
    const double big = dq.cwiseAbs().maxCoeff();
    if (big > 0.2) dq *= 0.2 / big;
    q_ = chain_.clampToLimits(q_ + dq);
    wMc_ = wMb_ * chain_.forward(q_);
  }
  setpoints_.clear();
  return taskSpaceError(target, wMc_);
}

}  // namespace visnav::sim
