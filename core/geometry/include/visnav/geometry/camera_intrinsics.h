#pragma once
// Pinhole intrinsics K with radial/tangential distortion in OpenCV's order (eq. 2.1-2.3).

#include <array>
#include <cmath>

namespace visnav::geometry {

struct CameraIntrinsics {
  int width = 640;
  int height = 480;
  double fx = 525.0;
  double fy = 525.0;
  double cx = 319.5;
  double cy = 239.5;
  /// k1, k2, p1, p2, k3 (OpenCV order); all zero = no distortion.
  std::array<double, 5> distortion{0, 0, 0, 0, 0};

  /// width x height, focal length `focal` px on both axes, principal point at the image centre
  /// (the servo scenes' camera is centred(640, 480, 600)).
  static CameraIntrinsics centred(int width, int height, double focal) {
    CameraIntrinsics k;
    k.width = width;
    k.height = height;
    k.fx = k.fy = focal;
    k.cx = 0.5 * (width - 1);
    k.cy = 0.5 * (height - 1);
    return k;
  }

  bool hasDistortion() const {
    for (double d : distortion)
      if (d != 0.0) return true;
    return false;
  }
};

/// Parabolic catadioptric camera (eq. 2.8, fig. 2.1). The mirror axis is vertical, the image
/// centre looks at the nadir (blind spot: the camera itself), the rim at the highest elevation.
/// A ray at elevation e (radians above the horizon) lands at radius r = h * tan((pi/2 + e) / 2)
/// from the image centre; h is the mirror parameter in pixels (the radius of the horizon).
struct ParabolicOmniModel {
  int size = 640;                  ///< square image, pixels
  double h = 197.0;                ///< mirror parameter, pixels
  double minElevationDeg = -35.0;  ///< lowest elevation seen (inner rim of the image ring)
  double maxElevationDeg = 25.0;   ///< highest elevation seen (outer rim)

  double centre() const { return 0.5 * (size - 1); }
  /// Image radius of a ray at elevation e (radians): r = h tan((pi/2 + e)/2), from eq. 2.8.
  double radiusForElevation(double elevationRad) const;
  /// Inverse of radiusForElevation.
  double elevationForRadius(double radiusPx) const;
  /// Radius inside which the image is the blind spot (elevations below minElevationDeg).
  double blindSpotRadius() const;
  /// Outer radius of the image ring (maxElevationDeg).
  double outerRadius() const;
};

}  // namespace visnav::geometry
