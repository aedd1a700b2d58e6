#pragma once
// An eye-in-hand arm driven by Cartesian camera-twist commands (look-and-move, thesis sec. 2.6):
// damped-least-squares inverse differential kinematics turn the twist into joint-speed
// setpoints, a joint controller follows them after a latency, joint position and speed limits
// are enforced, and the part of the twist the arm cannot execute (a missing DOF, a limit) is
// reported per step.

#include <Eigen/Core>
#include <deque>

#include "visnav/sim/camera_carrier.h"
#include "visnav/sim/serial_chain.h"

namespace visnav::sim {

struct ArmSettings {
  /// Delay between a command and the joint controller acting on it, s (fractions of an
  /// iteration are integrated exactly: the setpoint switches inside the step).
  double latency = 0.0;
  /// Damped least squares: lambda^2 = (1 - (s_min / eps)^2) lambdaMax^2 when the smallest
  /// singular value s_min of the tool Jacobian is below eps, else 0 (Maciejewski/Klein).
  double lambdaMax = 0.05;
  double singularThreshold = 0.05;
};

/// qdot = sum_i s_i / (s_i^2 + lambda^2) v_i u_i^T twist over the SVD J = U S V^T, with the
/// adaptive damping of ArmSettings.
Eigen::VectorXd dampedLeastSquares(const Eigen::MatrixXd& jacobian, const Twist6& twist,
                                   const ArmSettings& settings);

class EyeInHandArm final : public CameraCarrier {
 public:
  /// The arm with its base at wMb, joints at q (must be within the limits).
  EyeInHandArm(SerialChain chain, const Eigen::Isometry3d& wMb, const Eigen::VectorXd& q,
               ArmSettings settings = {});

  const Eigen::Isometry3d& pose() const override { return wMc_; }
  CarrierStep apply(const servo::CameraTwist& twist, double dt) override;
  std::string name() const override { return chain_.name(); }

  /// Joint speeds (rad/s) for the twist at the current joints, with the position limits
  /// (a joint that would leave its range in dt is stopped at the limit and the others
  /// re-solved) and the speed limits (all speeds scaled together) applied. Fills `step`.
  Eigen::VectorXd resolve(const servo::CameraTwist& twist, double dt, CarrierStep& step) const;

  /// Position-level IK from the current joints towards the camera pose wMc (DLS iterations
  /// within the limits); sets the joints and returns the remaining task-space error.
  TaskSpaceError moveTowards(const Eigen::Isometry3d& wMc, int iterations = 400);

  const Eigen::VectorXd& joints() const { return q_; }
  void setJoints(const Eigen::VectorXd& q);
  const SerialChain& chain() const { return chain_; }
  const Eigen::Isometry3d& base() const { return wMb_; }
  const ArmSettings& settings() const { return settings_; }
  /// Smallest singular value of the tool Jacobian at the current joints.
  double smallestSingularValue() const;

 private:
  SerialChain chain_;
  Eigen::Isometry3d wMb_;
  Eigen::VectorXd q_;
  ArmSettings settings_;
  Eigen::Isometry3d wMc_;
  std::deque<Eigen::VectorXd> setpoints_;  ///< newest first: [0] = commanded this iteration
};

}  // namespace visnav::sim
