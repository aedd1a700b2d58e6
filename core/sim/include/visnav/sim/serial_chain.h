#pragma once
// A serial chain of revolute joints in standard Denavit-Hartenberg parameters, with a fixed
// tool (camera) transform after the last link: forward kinematics and the geometric Jacobian of
// the tool, expressed in the tool's own frame (the frame a camera twist is commanded in).

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace visnav::sim {

/// One revolute joint, standard DH: A_i = Rz(theta_i + offset) Tz(d) Tx(a) Rx(alpha).
struct DhJoint {
  std::string name;
  double a = 0.0;              ///< m, link length
  double alpha = 0.0;          ///< rad, link twist
  double d = 0.0;              ///< m, link offset
  double offset = 0.0;         ///< rad, added to the joint variable
  double minAngle = -3.14159;  ///< rad, joint position limits (in the joint variable)
  double maxAngle = 3.14159;
  double maxSpeed = 1.5;  ///< rad/s, joint velocity limit
};

class SerialChain {
 public:
  SerialChain(std::string name, std::vector<DhJoint> joints,
              const Eigen::Isometry3d& flangeMtool = Eigen::Isometry3d::Identity());

  int dofs() const { return int(joints_.size()); }
  const std::vector<DhJoint>& joints() const { return joints_; }
  const std::string& name() const { return name_; }
  const Eigen::Isometry3d& flangeMtool() const { return flangeMtool_; }

  /// Base to tool (bMt) for the joint angles q (size dofs()).
  Eigen::Isometry3d forward(const Eigen::VectorXd& q) const;
  /// Base to the frame of joint i's link (i = 0 ... dofs()-1: after joint i+1; frame -1 = base).
  std::vector<Eigen::Isometry3d> linkFrames(const Eigen::VectorXd& q) const;
  /// Geometric Jacobian (6 x dofs) of the tool: [v; w] of the tool in the tool frame per unit
  /// joint speed (v = velocity of the tool origin).
  Eigen::MatrixXd toolJacobian(const Eigen::VectorXd& q) const;

  bool withinLimits(const Eigen::VectorXd& q, double tolerance = 1e-12) const;
  Eigen::VectorXd clampToLimits(const Eigen::VectorXd& q) const;

 private:
  std::string name_;
  std::vector<DhJoint> joints_;
  Eigen::Isometry3d flangeMtool_;
};

}  // namespace visnav::sim
