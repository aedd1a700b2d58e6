#pragma once
// Time to contact in a peripheral view (sec. 3.3.2) from the bearing of a point and its rate:
// ttc = cos(phi) sin(phi) / phi_dot (eq. 3.4), phi = azimuth of the point from the driving
// direction. The focus of expansion lies outside the peripheral view, so eq. 3.3 does not apply.

#include <Eigen/Core>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/vision/optical_flow.h"

namespace visnav::vision {

struct PeripheralTimeToContactSettings {
  /// Bearings used, degrees from the driving direction (eq. 3.4 is ill-conditioned near 0
  /// and 90 deg, where sin or cos vanish together with phi_dot).
  double minBearingDeg = 20.0;
  double maxBearingDeg = 80.0;
  double maxTtc = 60.0;
  int minEstimates = 3;
};

struct PeripheralTimeToContact {
  double ttc = 0.0;         ///< median of the estimates, s; 0 = none
  double confidence = 0.0;  ///< eq. 3.5 (fixed) over the estimates, [0, 1]
  int estimates = 0;
};

/// `flow` (rotation purged) measured in a view with intrinsics `view` whose axes in the robot's
/// omni frame are the columns of `oRv` (OmniPerspectiveView::oRv(); z of O = driving direction).
PeripheralTimeToContact peripheralTimeToContact(
    const FlowField& flow, const geometry::CameraIntrinsics& view, const Eigen::Matrix3d& oRv,
    const PeripheralTimeToContactSettings& settings = {});

}  // namespace visnav::vision
