#pragma once
// The virtual camera plane (thesis sec. 4.2, eq. 4.3-4.6): image points of the pan-tilt camera
// mapped onto a virtual camera whose orientation is fixed to the robot body, whatever the pan
// and tilt. Assumption 1 of sec. 4.2 (the pan and tilt axes pass through the focal point, as in
// docs/frames.md) makes the map a pure rotation of the viewing ray, a function of the intrinsics,
// pan and tilt only:
//   b_ref = R_ref<-C(pan, tilt) K^-1 [u v 1]^T                           (eq. 4.4-4.6)
//   vertical plane:   x_V = b.x / b.z,   y_V = b.y / b.z     (looks along the heading)
//   horizontal plane: x_V = b.x / -b.y,  y_V = b.z / -b.y    (looks up; the intersection of
//                     the ray with the plane, the factor lambda / (-b . z_V) of eq. 4.4)
// with C_ref the camera at pan = tilt = 0 (x right, y down, z forward). Points come out in
// NORMALISED virtual coordinates (divide by nothing more; multiply by a focal to get pixels).
// The horizontal plane is chosen when the optical axis is elevated above 45 degrees
// (docs/thesis-errata.md, sec. 4.2: the thesis says "pan angle", the elevation is meant).

#include <optional>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/navigation/homing_controller.h"

namespace visnav::navigation {

struct PlanePoint {
  double x = 0.0, y = 0.0;
};

/// Horizontal when the elevation of the optical axis (the tilt; pan turns about the vertical)
/// exceeds 45 degrees, else vertical (sec. 4.2).
VirtualPlaneKind choosePlane(double tilt);

/// eq. 4.4-4.6 on a normalised, undistorted point (xn, yn) of the camera at (pan, tilt):
/// normalised virtual coordinates, nullopt when the ray does not meet the plane in front of the
/// virtual camera (or within `parallel` of it).
std::optional<PlanePoint> normalisedToVirtual(double xn, double yn, double pan, double tilt,
                                              VirtualPlaneKind kind, double parallel = 1e-6);
/// The inverse: the normalised point of the camera at (pan, tilt) on the ray through a virtual
/// point; nullopt when it lies behind that camera.
std::optional<PlanePoint> virtualToNormalised(const PlanePoint& p, double pan, double tilt,
                                              VirtualPlaneKind kind, double parallel = 1e-6);

/// A virtual point as the robot sees it after turning by `yaw` (rad, + left) about its vertical
/// axis: on the vertical plane the ray turns about y, on the horizontal one the point turns in
/// the plane. Used to bring features seen `yaw` ago into the current heading (image latency);
/// nullopt when the ray ends up behind the virtual camera.
std::optional<PlanePoint> turnedVirtual(const PlanePoint& p, double yaw, VirtualPlaneKind kind,
                                        double parallel = 1e-6);

class VirtualCameraPlane {
 public:
  VirtualCameraPlane(const geometry::CameraIntrinsics& camera, VirtualPlaneKind kind)
      : camera_(camera), kind_(kind) {}

  VirtualPlaneKind kind() const { return kind_; }
  const geometry::CameraIntrinsics& camera() const { return camera_; }

  /// eq. 4.3: pixel (u, v) of the camera at (pan, tilt) -> normalised virtual coordinates;
  /// nullopt when the ray does not meet the plane in front of the virtual camera (behind it, or
  /// within 1e-6 of parallel), or the pixel is not finite. Distortion is removed first.
  std::optional<PlanePoint> toVirtual(double u, double v, double pan, double tilt) const;
  /// The inverse: a virtual point back into the pixel of the camera at (pan, tilt) (eq. 4.7's
  /// T_CV^CR); nullopt when it lies behind that camera. No distortion is applied.
  std::optional<PlanePoint> toImage(const PlanePoint& p, double pan, double tilt) const;

 private:
  geometry::CameraIntrinsics camera_;
  VirtualPlaneKind kind_;
};

}  // namespace visnav::navigation
