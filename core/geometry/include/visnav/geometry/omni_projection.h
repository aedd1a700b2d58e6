#pragma once
// Projection and back-projection of the parabolic omni camera (eq. 2.8) in the omni viewpoint
// frame O (docs/frames.md): y up (mirror axis), z = azimuth 0 (the heading), x = the robot's
// left. A ray at azimuth a (from z towards x) and elevation e lands at
//   r = h tan((pi/2 + e)/2),   u = c - r sin a,   v = c - r cos a
// which is the convention of the OSG render service (plugins/sim-osg/src/render).

#include <Eigen/Core>
#include <optional>

#include "visnav/geometry/camera_intrinsics.h"

namespace visnav::geometry {

/// Azimuth (rad, from z towards x) and elevation (rad above the horizontal) of a ray in O.
struct OmniDirection {
  double azimuth = 0.0;
  double elevation = 0.0;
};

OmniDirection omniDirection(const Eigen::Vector3d& ray_o);
/// Unit ray in O of an azimuth/elevation.
Eigen::Vector3d omniRay(const OmniDirection& d);

/// Pixel (u, v) of a ray in O, for any elevation (the result may lie outside the visible ring).
Eigen::Vector2d projectOmniUnchecked(const ParabolicOmniModel& model, const Eigen::Vector3d& ray_o);
/// Pixel of a ray, nullopt when its elevation is outside [minElevationDeg, maxElevationDeg].
std::optional<Eigen::Vector2d> projectOmni(const ParabolicOmniModel& model,
                                           const Eigen::Vector3d& ray_o);
/// Unit ray in O through an omni pixel (inverse of projectOmniUnchecked).
Eigen::Vector3d backProjectOmni(const ParabolicOmniModel& model, const Eigen::Vector2d& pixel);

}  // namespace visnav::geometry
