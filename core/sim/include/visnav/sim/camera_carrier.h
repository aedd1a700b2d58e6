#pragma once
// What carries the servo camera: a free-flying camera, or an eye-in-hand arm driven by Cartesian
// camera-twist commands (look-and-move). One step executes one commanded twist for dt and reports
// the part of it the carrier cannot execute (the free camera executes everything).

#include <Eigen/Geometry>
#include <string>

#include "visnav/servo/camera_twist.h"
#include "visnav/sim/free_flying_camera.h"

namespace visnav::sim {

using Twist6 = Eigen::Matrix<double, 6, 1>;  ///< [v m/s; w rad/s], camera frame

/// The report of one step.
struct CarrierStep {
  servo::CameraTwist commanded;  ///< what the controller asked for
  /// The twist the kinematics resolve it to (J qdot, camera frame, before latency).
  servo::CameraTwist executable;
  Twist6 nonExecutable = Twist6::Zero();  ///< commanded - executable
  double nonExecutableLinear = 0.0;       ///< m/s, |v part|
  double nonExecutableAngular = 0.0;      ///< rad/s, |w part|
  /// Components that are not executed, e.g. "vx,wy" (empty: all executed); see
  /// nonExecutableAxes().
  std::string nonExecutableAxes;
  bool jointLimitHit = false;  ///< a joint was stopped at a position limit
  bool speedLimitHit = false;  ///< the joint speeds were scaled down to their limits
};

/// "vx,vy,vz,wx,wy,wz" subset whose non-executed part exceeds 1 % of the commanded linear
/// (angular) speed plus a floor of 1e-5 m/s (1e-5 rad/s).
std::string nonExecutableAxes(const Twist6& commanded, const Twist6& nonExecutable);

class CameraCarrier {
 public:
  virtual ~CameraCarrier() = default;
  /// World to camera (docs/frames.md camera axes).
  virtual const Eigen::Isometry3d& pose() const = 0;
  /// Execute the commanded twist (camera frame) for dt seconds.
  virtual CarrierStep apply(const servo::CameraTwist& twist, double dt) = 0;
  virtual std::string name() const = 0;
};

/// The free-flying camera: executes every twist exactly (FreeFlyingCamera::apply).
class FreeCameraCarrier final : public CameraCarrier {
 public:
  explicit FreeCameraCarrier(const Eigen::Isometry3d& wMc) : body_(wMc) {}
  const Eigen::Isometry3d& pose() const override { return body_.pose(); }
  CarrierStep apply(const servo::CameraTwist& twist, double dt) override;
  std::string name() const override { return "free"; }

 private:
  FreeFlyingCamera body_;
};

}  // namespace visnav::sim
