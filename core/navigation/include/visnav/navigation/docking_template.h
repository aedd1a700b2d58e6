#pragma once
// The docking station's artificial template (thesis sec. 4.4.1, fig. 4.7): four round markers
// on the station's vertical front face, and the vertical virtual camera plane (eq. 4.3-4.6) the
// Jacobian controller (a) works on.
//
// Marker order is fixed by the template: index 0 and 1 are the UPPER pair (0 left, 1 right as
// seen from the front), 2 and 3 the LOWER pair (2 left, 3 right). The angular distortion
// criterion (sec. 4.4.1) is the slope of the line through the upper pair.

#include <array>
#include <string>
#include <vector>

#include "visnav/navigation/virtual_camera_plane.h"  // PlanePoint, eq. 4.3-4.6

namespace visnav::navigation {

struct DockingTemplate {
  /// Marker centres on the front face, metres from its centre: x to the right when facing the
  /// face, y up. In template order (upper-left, upper-right, lower-left, lower-right).
  std::array<PlanePoint, 4> markers{};
  double markerRadius = 0.03;  ///< m

  /// The template from markers in any order (e.g. a world file's list): sorted into template
  /// order. Throws std::invalid_argument naming what is wrong (not four markers, two markers
  /// at the same height in the wrong pair, a degenerate layout).
  static DockingTemplate fromMarkers(const std::vector<PlanePoint>& markers, double radius);
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// How far the template is ahead of the pan-tilt point (metres along the robot's heading), from
/// its markers on the vertical virtual plane (unit depth, `onPlane` in template order): the
/// lengths of the upper and lower marker pairs over the template's. Off the robot's axis the
/// plane stretches the pairs, and the depth reads short, by about the cosine of the bearing
/// (0.52 m for 0.69 m at 38 deg; tests/navigation/test_docking.cpp).
double templateDepth(const DockingTemplate& t, const std::array<PlanePoint, 4>& onPlane);

/// The pan-tilt camera's normalised image point (OpenCV camera axes) moved onto the vertical
/// virtual camera plane of the robot (pan = tilt = 0): the rotation of eq. 4.6 about the
/// pan-tilt point (assumption 1 of sec. 4.2), then the intersection with the plane (eq. 4.4-4.5).
/// pan > 0 turns the camera left, tilt > 0 up (docs/frames.md). Returns false when the ray does
/// not hit the plane in front of the robot. (normalisedToVirtual on the vertical plane.)
bool toVerticalVirtualPlane(double xn, double yn, double pan, double tilt, PlanePoint& out);
/// Inverse: the ray through a virtual-plane point as a normalised point of the camera at
/// (pan, tilt); false when it lies behind that camera.
bool fromVerticalVirtualPlane(const PlanePoint& p, double pan, double tilt, PlanePoint& out);

}  // namespace visnav::navigation
