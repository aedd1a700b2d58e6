#pragma once
// The 3D view's viewpoint: an eye orbiting a target point, in the world frame W (y up, docs/
// frames.md). yaw is the azimuth of the eye around the target, measured like θ (from world z
// towards world x); pitch its elevation above the horizontal; distance in metres.
//   eye = target + distance (cos(pitch) sin(yaw), sin(pitch), cos(pitch) cos(yaw))
// The view frame V is OpenCV's camera frame (x right, y down, z forward), what
// RenderBackend::renderSceneView takes as wMv (geometry::orbitPose): z_V = (target - eye)/|.|,
// x_V = (cos yaw, 0, -sin yaw) whatever the pitch, so looking straight down (top-down) keeps
// the orientation the view had just below the pole.

#include <Eigen/Geometry>
#include <numbers>

namespace visnav::ui {

struct OrbitCamera {
  static constexpr double kMinPitch = 2.0 * std::numbers::pi / 180.0;
  static constexpr double kMaxPitch = std::numbers::pi / 2.0;  ///< straight down
  static constexpr double kMinDistance = 0.8, kMaxDistance = 60.0;

  Eigen::Vector3d target{0.0, 0.5, 0.0};
  double yaw = std::numbers::pi;                   ///< eye behind a robot heading along +z
  double pitch = 65.0 * std::numbers::pi / 180.0;  ///< high enough to see over 2.6 m walls
  double distance = 7.0;

  Eigen::Vector3d eye() const;
  /// Pose of the view frame V in W.
  Eigen::Isometry3d wMv() const;

  /// Orbit by angles (rad); pitch stays within [kMinPitch, kMaxPitch].
  void orbit(double dyaw, double dpitch);
  /// Zoom in (steps > 0) or out; 15 % of the distance per step.
  void zoom(double steps);
  /// Move the target in the floor plane so the scene follows a drag of (dx, dy) pixels on an
  /// image with focal length focalPx.
  void pan(double dxPx, double dyPx, double focalPx);
};

}  // namespace visnav::ui
