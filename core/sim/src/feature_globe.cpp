#include "visnav/sim/feature_globe.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace visnav::sim {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Box {
  double lat0, lat1, lon0, lon1;
};

// Coarse continents: enough that the Pacific is the one wide ocean between the start above
// the Arctic at 180° E and the south pole, with land routes over the Americas and over
// Asia - Australia.
constexpr Box kLand[] = {
    {25, 70, -130, -60}, {15, 30, -115, -85},  {55, 70, -165, -130}, {60, 82, -55, -20},
    {-20, 12, -80, -35}, {-55, -20, -75, -50}, {40, 75, -10, 140},   {10, 40, 60, 120},
    {50, 70, 140, 175},  {-35, 35, 10, 50},    {5, 35, -15, 10},     {-40, -12, 113, 153},
    {-10, 5, 95, 140},
};

double wrapLongitude(double lon) {
  lon = std::fmod(lon + 180.0, 360.0);
  if (lon < 0) lon += 360.0;
  return lon - 180.0;
}

}  // namespace

bool globeIsLand(double lat, double lon) {
  if (lat > 78.0 || lat < -65.0) return true;
  lon = wrapLongitude(lon);
  for (const auto& b : kLand)
    if (lat >= b.lat0 && lat <= b.lat1 && lon >= b.lon0 && lon <= b.lon1) return true;
  return false;
}

Eigen::Vector3d globeDirection(double lat, double lon) {
  return {std::cos(lat * kDeg) * std::cos(lon * kDeg), std::cos(lat * kDeg) * std::sin(lon * kDeg),
          std::sin(lat * kDeg)};
}

FeatureScene featureGlobe(const GlobeSettings& s) {
  FeatureScene scene;
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0), rad(0.002, 0.006);
  const double area = 4.0 * std::numbers::pi * s.radius * s.radius;
  const double densest = std::max(s.landDensity, s.oceanDensity);
  const int draws = int(std::ceil(area * densest));
  for (int i = 0; i < draws; ++i) {
    // Uniform on the sphere, thinned to the local density.
    const double z = 2.0 * u01(rng) - 1.0, lon = 360.0 * u01(rng) - 180.0;
    const double lat = std::asin(z) / kDeg;
    const double keep = (globeIsLand(lat, lon) ? s.landDensity : s.oceanDensity) / densest;
    const double a = 2.0 * std::numbers::pi * u01(rng), r = rad(rng);
    if (u01(rng) >= keep) continue;
    SceneFeature f;
    f.normal = globeDirection(lat, lon);
    f.position = s.radius * f.normal;
    const Eigen::Vector3d east = Eigen::Vector3d::UnitZ().cross(f.normal).normalized();
    const Eigen::Vector3d north = f.normal.cross(east);
    f.direction = std::cos(a) * east + std::sin(a) * north;
    f.radius = r;
    f.id = int(scene.features.size());
    scene.features.push_back(f);
  }
  scene.centre = Eigen::Vector3d::Zero();
  return scene;
}

Eigen::Isometry3d globeCamera(double lat, double lon, double distance, double rollDeg) {
  const Eigen::Vector3d n = globeDirection(lat, lon), south = -Eigen::Vector3d::UnitZ();
  Eigen::Vector3d axis = south.cross(n);
  const double angle = std::acos(std::clamp(south.dot(n), -1.0, 1.0));
  axis = axis.norm() > 1e-12 ? axis.normalized() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d up = Eigen::AngleAxisd(angle, axis) * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d zc = -n, yc = -up, xc = yc.cross(zc);
  Eigen::Isometry3d wMc = Eigen::Isometry3d::Identity();
  wMc.linear().col(0) = xc;
  wMc.linear().col(1) = yc;
  wMc.linear().col(2) = zc;
  wMc.linear() = wMc.linear() * Eigen::AngleAxisd(rollDeg * kDeg, Eigen::Vector3d::UnitZ());
  wMc.translation() = distance * n;
  return wMc;
}

}  // namespace visnav::sim
