#pragma once
// A free-flying 6-DOF camera for pure servoing studies (sec. 2.5): it executes the commanded
// camera twist exactly for one iteration, and the oracle's task-space error to a desired pose.

#include <Eigen/Geometry>

namespace visnav::sim {

class FreeFlyingCamera {
 public:
  explicit FreeFlyingCamera(const Eigen::Isometry3d& wMc) : wMc_(wMc) {}
  /// Integrate the twist (v m/s, w rad/s, both in the camera frame) over dt seconds: the
  /// exponential map of SE(3), exact for a twist held constant over the step.
  void apply(const Eigen::Vector3d& v, const Eigen::Vector3d& w, double dt);
  const Eigen::Isometry3d& pose() const { return wMc_; }
  void setPose(const Eigen::Isometry3d& wMc) { wMc_ = wMc; }

 private:
  Eigen::Isometry3d wMc_;
};

/// Pose error of the camera wMc relative to the desired camera wMcd, in the desired camera's
/// frame (c*Mc): translation in m, rotation vector (axis x angle) in rad.
struct TaskSpaceError {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d rotation = Eigen::Vector3d::Zero();
  double translationNorm() const { return translation.norm(); }
  double angle() const { return rotation.norm(); }
};

TaskSpaceError taskSpaceError(const Eigen::Isometry3d& wMcd, const Eigen::Isometry3d& wMc);

/// The camera displaced from wMcd by `offset` (m, along the desired camera's x right, y down,
/// z optical axis) and rotated by `rotation` about the desired camera's axes.
Eigen::Isometry3d displacedCamera(const Eigen::Isometry3d& wMcd, const Eigen::Vector3d& offset,
                                  const Eigen::Matrix3d& rotation);

}  // namespace visnav::sim
