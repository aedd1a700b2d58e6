#pragma once
// The globe of sec. 6.4.1 for the projected-feature camera: features on a sphere, dense on the
// land of a coarse procedural world map and sparse on the oceans (the texture of the Blue Marble
// map has the same contrast), and the camera poses around it. Latitude and longitude in degrees;
// the globe's frame: z towards the north pole, x towards latitude 0, longitude 0.

#include <Eigen/Geometry>
#include <cstdint>

#include "visnav/sim/projected_feature_camera.h"

namespace visnav::sim {

struct GlobeSettings {
  double radius = 0.3;           ///< m
  double landDensity = 6000.0;   ///< features per m² on land and the polar ice
  double oceanDensity = 1500.0;  ///< per m² on the oceans
  std::uint64_t seed = 1;
};

/// The coarse world map: continents as latitude/longitude boxes, ice beyond 78° N and 65° S.
bool globeIsLand(double latitudeDeg, double longitudeDeg);

/// Unit vector from the centre to (latitude, longitude).
Eigen::Vector3d globeDirection(double latitudeDeg, double longitudeDeg);

FeatureScene featureGlobe(const GlobeSettings& settings = {});

/// A camera `distance` from the centre above (latitude, longitude), looking at the centre, its
/// image "up" the parallel transport of the south pole's longitude-0 direction along the great
/// circle from the south pole: smooth everywhere but at the north pole, so every approach to
/// the south pole sees the goal view upright. `rollDeg` turns it about the optical axis.
Eigen::Isometry3d globeCamera(double latitudeDeg, double longitudeDeg, double distance,
                              double rollDeg = 0.0);

}  // namespace visnav::sim
