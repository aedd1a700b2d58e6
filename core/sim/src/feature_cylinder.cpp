#include "visnav/sim/feature_cylinder.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace visnav::sim {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

int cylinderBand(const CylinderSettings& s, double z) {
  return z > s.skyAbove ? 1 : z < s.groundBelow ? 2 : 0;
}

FeatureScene featureCylinder(const CylinderSettings& s) {
  FeatureScene scene;
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0), rad(0.002, 0.006);
  const double height = s.top - s.bottom;
  const double area = std::numbers::pi * s.radius * height;  // half the mantle
  const double densest = std::max({s.panoramaDensity, s.skyDensity, s.groundDensity});
  const double density[] = {s.panoramaDensity, s.skyDensity, s.groundDensity};
  const int draws = int(std::ceil(area * densest));
  for (int i = 0; i < draws; ++i) {
    const double azimuth = (u01(rng) - 0.5) * std::numbers::pi, z = s.bottom + height * u01(rng);
    const double a = 2.0 * std::numbers::pi * u01(rng), r = rad(rng);
    if (u01(rng) >= density[cylinderBand(s, z)] / densest) continue;
    SceneFeature f;
    const Eigen::Vector3d radial(std::cos(azimuth), std::sin(azimuth), 0.0);
    f.position = s.radius * radial + Eigen::Vector3d(0, 0, z);
    f.normal = -radial;  // the inside faces the axis
    const Eigen::Vector3d along(-std::sin(azimuth), std::cos(azimuth), 0.0);
    f.direction = std::cos(a) * along + std::sin(a) * Eigen::Vector3d::UnitZ();
    f.radius = r;
    f.id = int(scene.features.size());
    scene.features.push_back(f);
  }
  scene.centre = Eigen::Vector3d(0, 0, 0.5 * (s.bottom + s.top));
  return scene;
}

Eigen::Isometry3d cylinderCamera(double azimuthDeg, double height, double rollDeg) {
  const double c = std::cos(azimuthDeg * kDeg), s = std::sin(azimuthDeg * kDeg);
  const Eigen::Vector3d zc(c, s, 0.0), yc(0, 0, -1), xc = yc.cross(zc);
  Eigen::Isometry3d wMc = Eigen::Isometry3d::Identity();
  wMc.linear().col(0) = xc;
  wMc.linear().col(1) = yc;
  wMc.linear().col(2) = zc;
  wMc.linear() = wMc.linear() * Eigen::AngleAxisd(rollDeg * kDeg, Eigen::Vector3d::UnitZ());
  wMc.translation() = Eigen::Vector3d(0, 0, height);
  return wMc;
}

}  // namespace visnav::sim
