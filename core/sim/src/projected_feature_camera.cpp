#include "visnav/sim/projected_feature_camera.h"

#include <cmath>
#include <numbers>
#include <unordered_map>

namespace visnav::sim {

namespace {

void addFace(FeatureScene& s, const Eigen::Isometry3d& wMf, double w, double h, int count,
             std::mt19937_64& rng) {
  std::uniform_real_distribution<double> ux(-0.5 * w, 0.5 * w), uy(-0.5 * h, 0.5 * h),
      ang(0.0, 2.0 * std::numbers::pi), rad(0.002, 0.006);
  for (int i = 0; i < count; ++i) {
    SceneFeature f;
    f.position = wMf * Eigen::Vector3d(ux(rng), uy(rng), 0.0);
    const double a = ang(rng);
    f.direction = wMf.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    f.normal = wMf.linear() * -Eigen::Vector3d::UnitZ();
    f.radius = rad(rng);
    f.id = int(s.features.size());
    s.features.push_back(f);
  }
}

}  // namespace

FeatureScene texturedPoster(double width, double height, int count, std::uint64_t seed,
                            const Eigen::Isometry3d& wMo) {
  FeatureScene s;
  std::mt19937_64 rng(seed);
  addFace(s, wMo, width, height, count, rng);
  s.centre = wMo.translation();
  return s;
}

FeatureScene texturedCuboid(const Eigen::Vector3d& size, int countPerFace, std::uint64_t seed,
                            const Eigen::Isometry3d& wMo) {
  FeatureScene s;
  std::mt19937_64 rng(seed);
  // Each face: a frame whose -z is the outward normal, at half the extent from the centre.
  struct Face {
    Eigen::Matrix3d r;
    double offset, w, h;
  };
  const auto rot = [](double angle, const Eigen::Vector3d& axis) {
    return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  };
  const double pi = std::numbers::pi;
  const Face faces[] = {
      {Eigen::Matrix3d::Identity(), size.z(), size.x(), size.y()},        // front (-z)
      {rot(pi, Eigen::Vector3d::UnitY()), size.z(), size.x(), size.y()},  // back (+z)
      {rot(-pi / 2, Eigen::Vector3d::UnitY()), size.x(), size.z(), size.y()},
      {rot(pi / 2, Eigen::Vector3d::UnitY()), size.x(), size.z(), size.y()},
      {rot(pi / 2, Eigen::Vector3d::UnitX()), size.y(), size.x(), size.z()},
      {rot(-pi / 2, Eigen::Vector3d::UnitX()), size.y(), size.x(), size.z()},
  };
  for (const auto& f : faces) {
    Eigen::Isometry3d oMf = Eigen::Isometry3d::Identity();
    oMf.linear() = f.r;
    oMf.translation() = f.r * Eigen::Vector3d(0, 0, -0.5 * f.offset);
    addFace(s, wMo * oMf, f.w, f.h, countPerFace, rng);
  }
  s.centre = wMo.translation();
  return s;
}

ProjectedFeatureCamera::ProjectedFeatureCamera(const geometry::CameraIntrinsics& camera,
                                               FeatureScene scene, FeatureNoise noise,
                                               std::uint64_t seed)
    : camera_(camera), scene_(std::move(scene)), noise_(noise), rng_(seed) {}

ProjectedView ProjectedFeatureCamera::view(const Eigen::Isometry3d& wMc) {
  return project(wMc, &rng_);
}

ProjectedView ProjectedFeatureCamera::exactView(const Eigen::Isometry3d& wMc) const {
  return project(wMc, nullptr);
}

ProjectedView ProjectedFeatureCamera::project(const Eigen::Isometry3d& wMc,
                                              std::mt19937_64* rng) const {
  ProjectedView out;
  out.features.kind = vision::ExtractorKind::Sift;
  const Eigen::Isometry3d cMw = wMc.inverse();
  const Eigen::Vector3d eye = wMc.translation();
  std::normal_distribution<double> n01(0.0, 1.0);
  const auto noise = [&](double sd) { return rng && sd > 0 ? sd * n01(*rng) : 0.0; };
  const double f = 0.5 * (camera_.fx + camera_.fy);
  const bool oblique = scene_.maxIncidenceDeg < 90.0;
  const double cosIncidence = std::cos(scene_.maxIncidenceDeg * std::numbers::pi / 180.0);
  for (const auto& sf : scene_.features) {
    const double facing = sf.normal.dot(eye - sf.position);
    if (facing <= 0) continue;                                                    // facing away
    if (oblique && facing < cosIncidence * (eye - sf.position).norm()) continue;  // too oblique
    const Eigen::Vector3d p = cMw * sf.position;
    if (p.z() < 0.05) continue;
    // Orientation: the image direction of a short step along the feature's direction.
    const Eigen::Vector3d q = cMw * (sf.position + sf.radius * sf.direction);
    if (q.z() < 0.05) continue;
    const double u = camera_.fx * p.x() / p.z() + camera_.cx;
    const double v = camera_.fy * p.y() / p.z() + camera_.cy;
    const double uq = camera_.fx * q.x() / q.z() + camera_.cx;
    const double vq = camera_.fy * q.y() / q.z() + camera_.cy;
    vision::AugmentedFeature a;
    a.u = float(u + noise(noise_.pixelStd));
    a.v = float(v + noise(noise_.pixelStd));
    if (a.u < 0 || a.v < 0 || a.u > camera_.width - 1 || a.v > camera_.height - 1) continue;
    // OpenCV's angle: atan2 in image coordinates (v down) = clockwise as displayed, [0, 360)
    double phi =
        std::atan2(vq - v, uq - u) * 180.0 / std::numbers::pi + noise(noise_.orientationStdDeg);
    phi = std::fmod(phi, 360.0);
    if (phi < 0) phi += 360.0;
    a.phi = float(phi);
    a.sigma = float(f * sf.radius / p.z() * (1.0 + noise(noise_.scaleStdRelative)));
    a.response = 1.f;
    out.features.features.push_back(a);
    out.ids.push_back(sf.id);
  }
  return out;
}

std::vector<vision::FeatureMatch> matchByIdentity(const ProjectedView& current,
                                                  const ProjectedView& reference) {
  std::unordered_map<int, int> byId;
  for (std::size_t i = 0; i < reference.ids.size(); ++i) byId[reference.ids[i]] = int(i);
  std::vector<vision::FeatureMatch> m;
  for (std::size_t i = 0; i < current.ids.size(); ++i) {
    const auto it = byId.find(current.ids[i]);
    if (it != byId.end()) m.push_back({int(i), it->second, 0.f, 1.f});
  }
  return m;
}

}  // namespace visnav::sim
