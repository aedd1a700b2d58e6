#pragma once
// The Cartesian velocity a servo controller commands: a twist of the camera in its own frame C
// (x right, y down, z optical axis; docs/frames.md), and the saturation every controller applies.

#include <Eigen/Core>
#include <numbers>

namespace visnav::servo {

struct CameraTwist {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  ///< m/s, T_x T_y T_z
  Eigen::Vector3d w = Eigen::Vector3d::Zero();  ///< rad/s, omega_alpha omega_beta omega_gamma
  bool isZero() const { return v.isZero(0.0) && w.isZero(0.0); }
};

/// Per-axis limits (the iteration protocol: 0.2 m/s and 30 deg/s per axis).
struct VelocityLimits {
  double linear = 0.2;                               ///< m/s per axis
  double angular = 30.0 * std::numbers::pi / 180.0;  ///< rad/s per axis
};

/// Every axis within its limit, the direction of the whole twist kept: the twist is scaled by
/// the largest ratio |component| / limit when that exceeds 1. A non-finite twist becomes zero.
CameraTwist saturate(const CameraTwist& twist, const VelocityLimits& limits);

}  // namespace visnav::servo
