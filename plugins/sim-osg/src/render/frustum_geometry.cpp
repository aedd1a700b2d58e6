#include "frustum_geometry.h"

#include <cmath>
#include <numbers>

namespace visnav::simosg {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Direction of a ray at azimuth a (from z towards x, about +y) and elevation e, in O.
Eigen::Vector3d omniRay(double a, double e) {
  return {std::sin(a) * std::cos(e), std::sin(e), std::cos(a) * std::cos(e)};
}

}  // namespace

LineVertices panTiltFrustumLines(const Eigen::Isometry3d& wMc, const geometry::CameraIntrinsics& k,
                                 double depth) {
  // Camera-frame point at depth `depth` through pixel (u, v).
  auto at = [&](double u, double v) -> Eigen::Vector3d {
    return wMc * Eigen::Vector3d(depth * (u - k.cx) / k.fx, depth * (v - k.cy) / k.fy, depth);
  };
  const double left = -0.5, right = k.width - 0.5, top = -0.5, bottom = k.height - 0.5;
  const Eigen::Vector3d corners[4] = {at(left, top), at(right, top), at(right, bottom),
                                      at(left, bottom)};
  const Eigen::Vector3d apex = wMc.translation();
  LineVertices v;
  v.reserve(kPanTiltFrustumVertices);
  for (int i = 0; i < 4; ++i) {
    v.push_back(apex);
    v.push_back(corners[i]);
    v.push_back(corners[i]);
    v.push_back(corners[(i + 1) % 4]);
  }
  // The "up" tick: a triangle's two sides above the top edge, a fifth of the width wide.
  const double middle = 0.5 * (left + right), half = 0.1 * (right - left);
  const Eigen::Vector3d peak = at(middle, top - half * k.fy / k.fx);
  v.push_back(at(middle - half, top));
  v.push_back(peak);
  v.push_back(peak);
  v.push_back(at(middle + half, top));
  return v;
}

LineVertices omniFieldLines(const Eigen::Isometry3d& wMo, const geometry::ParabolicOmniModel& model,
                            double radius) {
  const double eMin = model.minElevationDeg * kDeg, eMax = model.maxElevationDeg * kDeg;
  auto point = [&](double a, double e) -> Eigen::Vector3d {
    return wMo * (radius * omniRay(a, e));
  };
  LineVertices v;
  v.reserve(kOmniFieldVertices);
  for (double e : {eMin, eMax})
    for (int i = 0; i < kOmniCircleSegments; ++i) {
      const double a0 = 2 * std::numbers::pi * i / kOmniCircleSegments;
      const double a1 = 2 * std::numbers::pi * (i + 1) / kOmniCircleSegments;
      v.push_back(point(a0, e));
      v.push_back(point(a1, e));
    }
  for (int m = 0; m < kOmniMeridians; ++m) {
    const double a = 2 * std::numbers::pi * m / kOmniMeridians;
    for (int j = 0; j < kOmniMeridianSegments; ++j) {
      v.push_back(point(a, eMin + (eMax - eMin) * j / kOmniMeridianSegments));
      v.push_back(point(a, eMin + (eMax - eMin) * (j + 1) / kOmniMeridianSegments));
    }
  }
  v.push_back(wMo.translation());
  v.push_back(point(0.0, 0.0));
  return v;
}

}  // namespace visnav::simosg
