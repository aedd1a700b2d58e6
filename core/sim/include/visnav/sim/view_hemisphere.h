#pragma once
// Views on a hemisphere around an object (sec. 6.4.3 and 6.5): a camera at azimuth, elevation
// and radius from the object's centre, looking at the centre. The frame: z up, azimuth about z
// from +x, elevation above the x-y plane. The image x axis runs along increasing azimuth, so the
// camera is defined everywhere, the pole included (there its roll follows the azimuth).

#include <Eigen/Geometry>
#include <vector>

namespace visnav::sim {

struct HemispherePose {
  double azimuthDeg = 0.0;
  double elevationDeg = 0.0;
  double radius = 0.0;  ///< m
};

/// The camera pose wMc (p_w = wMc p_c, docs/frames.md camera axes) of the view `p` around
/// `centre`, turned by `rollDeg` about its optical axis.
Eigen::Isometry3d hemisphereCamera(const HemispherePose& p,
                                   const Eigen::Vector3d& centre = Eigen::Vector3d::Zero(),
                                   double rollDeg = 0.0);

/// Azimuth (-180, 180], elevation and radius of `position` seen from `centre`.
HemispherePose hemispherePoseOf(const Eigen::Vector3d& position,
                                const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());

/// Great-circle angle between the directions of two views, degrees (radius ignored).
double hemisphereAngleDeg(const HemispherePose& a, const HemispherePose& b);

/// A grid of views at `radius`: rings evenly spaced in elevation from `minElevationDeg` to the
/// pole, the spacing s the nearest to `stepDeg`; each ring with about 360 cos(elevation) / s
/// views (arcs of about one spacing), the pole one view. Ring r starts at azimuth offsetDeg * r
/// (staggered rings).
std::vector<HemispherePose> hemisphereGrid(double radius, double stepDeg, double minElevationDeg,
                                           double offsetDeg = 0.0);

}  // namespace visnav::sim
