#pragma once
// The scenes of global servoing and look-then-move are built z up (an object's or the globe's
// frame: view_hemisphere.h, feature_globe.h); the render world W is y up (docs/frames.md). One
// conversion for every rendered bench.

#include <Eigen/Geometry>

namespace visnav::bench {

/// W from a z-up frame whose origin sits at `origin` in W: x stays, the frame's z is W's y and
/// its y is W's -z.
inline Eigen::Isometry3d worldFromZUp(const Eigen::Vector3d& origin) {
  Eigen::Isometry3d wMo = Eigen::Isometry3d::Identity();
  wMo.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  wMo.translation() = origin;
  return wMo;
}

}  // namespace visnav::bench
