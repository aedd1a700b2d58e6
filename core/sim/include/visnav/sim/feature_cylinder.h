#pragma once
// The semi-cylinder of sec. 6.4.2 for the projected-feature camera: features on the inside of a
// half cylinder, a dense panorama band between a sparse sky band above and a sparser ground band
// below (the thesis composed the panorama from photos), and the camera on the cylinder's axis
// looking at the wall. The frame: z up along the axis, the wall spanning azimuths -90° to 90°
// around +x.

#include <Eigen/Geometry>
#include <cstdint>

#include "visnav/sim/projected_feature_camera.h"

namespace visnav::sim {

struct CylinderSettings {
  double radius = 0.5;            ///< m, axis to wall
  double bottom = -0.35;          ///< m, the wall's lower edge
  double top = 0.6;               ///< m, its upper edge
  double groundBelow = -0.12;     ///< m: the ground band below this height
  double skyAbove = 0.3;          ///< m: the sky band above this height
  double panoramaDensity = 3000;  ///< features per m²
  double skyDensity = 150;
  double groundDensity = 600;
  std::uint64_t seed = 1;
};

FeatureScene featureCylinder(const CylinderSettings& settings = {});

/// Band of the wall at height z: 0 panorama, 1 sky, 2 ground.
int cylinderBand(const CylinderSettings& settings, double z);

/// A camera on the axis at `height`, looking at the wall at `azimuthDeg`, image up = world up,
/// turned by `rollDeg` about its optical axis.
Eigen::Isometry3d cylinderCamera(double azimuthDeg, double height, double rollDeg = 0.0);

}  // namespace visnav::sim
