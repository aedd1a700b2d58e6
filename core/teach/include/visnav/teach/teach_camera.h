#pragma once
// What teach mode stores about a camera with each view: its kind (omni / mono) and calibration.

#include <string>

#include "visnav/hardware/devices.h"
#include "visnav/store/view_records.h"

namespace visnav::teach {

struct TeachCamera {
  std::string name;  ///< the engine's frame name ("omni", "pantilt")
  store::CameraKind kind = store::CameraKind::Mono;
  /// Perspective: fx fy cx cy, size, distortion k1 k2 p1 p2 k3. Omni (parabolic mirror, eq. 2.8):
  /// fx = fy = h (mirror parameter), cx = cy = image centre, size x size, distortion =
  /// [h, min elevation deg, max elevation deg].
  store::ViewIntrinsics intrinsics;
  /// The pan-tilt unit's angles are stored with this camera's views (0 for a fixed camera).
  bool onPanTilt = false;
};

/// Described from the device (called once, before the engine starts).
TeachCamera describeCamera(const hardware::Camera& camera);

}  // namespace visnav::teach
