#pragma once
// The GL projection of an ideal pinhole K (no distortion), pixel-exact in OpenCV's convention:
// pixel (u, v) has its centre at integer coordinates, u = fx X/Z + cx, v = fy Y/Z + cy
// (eq. 2.1), v grows downwards. The image edges u = -0.5 and u = W - 0.5 (v likewise) become
// the frustum edges; after the bottom-up GL readback is flipped, row v is the top-first row.
// Private to src/render.

#include <osg/Matrixd>

#include "visnav/geometry/camera_intrinsics.h"

namespace visnav::simosg {

constexpr double kNear_m = 0.05;
constexpr double kFar_m = 100.0;

inline osg::Matrixd pinholeProjection(const geometry::CameraIntrinsics& k, double near_m = kNear_m,
                                      double far_m = kFar_m) {
  // At depth near_m the image spans x/z in [(-0.5 - cx)/fx, (W - 0.5 - cx)/fx]; GL's y is up,
  // so the top edge (v = -0.5) is y/z = (cy + 0.5)/fy.
  const double left = near_m * (-0.5 - k.cx) / k.fx;
  const double right = near_m * (k.width - 0.5 - k.cx) / k.fx;
  const double top = near_m * (k.cy + 0.5) / k.fy;
  const double bottom = -near_m * (k.height - 0.5 - k.cy) / k.fy;
  return osg::Matrixd::frustum(left, right, bottom, top, near_m, far_m);
}

}  // namespace visnav::simosg
