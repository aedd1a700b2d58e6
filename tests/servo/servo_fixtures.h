#pragma once
// Scenes and poses of the servo tests: the 0.6 x 0.4 m poster with the desired camera 0.5 m in
// front of it (x right, y down, z towards the poster), 640x480, fx = fy = 600.

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/servo/generic_moments.h"
#include "visnav/servo/matched_pairs.h"
#include "visnav/sim/free_flying_camera.h"
#include "visnav/sim/projected_feature_camera.h"

namespace visnav::testing {

constexpr double kDeg = std::numbers::pi / 180.0;

inline geometry::CameraIntrinsics servoCamera() {
  return geometry::CameraIntrinsics::centred(640, 480, 600.0);
}

/// The desired camera: distance d in front of the poster (poster in the world's z = 0 plane).
inline Eigen::Isometry3d desiredCamera(double d = 0.5) {
  Eigen::Isometry3d wMc = Eigen::Isometry3d::Identity();
  wMc.translation() = Eigen::Vector3d(0, 0, -d);
  return wMc;
}

inline Eigen::Matrix3d rotXYZ(double ax, double ay, double az) {
  return (Eigen::AngleAxisd(ax, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(ay, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(az, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

inline sim::FeatureScene poster(int count = 300, std::uint64_t seed = 7,
                                const Eigen::Vector3d& centre = Eigen::Vector3d::Zero(),
                                double width = 0.6, double height = 0.4) {
  Eigen::Isometry3d wMo = Eigen::Isometry3d::Identity();
  wMo.translation() = centre;
  return sim::texturedPoster(width, height, count, seed, wMo);
}

inline sim::FeatureNoise noNoise() {
  return {0.0, 0.0, 0.0};
}

/// The features of `scene` seen from wMc at least `margin` px inside the image: finite
/// differences around wMc then compare the same matched subset (no feature enters or leaves).
inline sim::FeatureScene visibleSubset(const sim::FeatureScene& scene,
                                       const geometry::CameraIntrinsics& k,
                                       const Eigen::Isometry3d& wMc, double margin) {
  const sim::ProjectedFeatureCamera cam(k, scene, noNoise(), 1);
  const auto view = cam.exactView(wMc);
  sim::FeatureScene out;
  out.centre = scene.centre;
  for (std::size_t i = 0; i < view.ids.size(); ++i) {
    const auto& f = view.features.features[i];
    if (f.u >= margin && f.v >= margin && f.u <= k.width - 1 - margin &&
        f.v <= k.height - 1 - margin)
      out.features.push_back(scene.features[std::size_t(view.ids[i])]);
  }
  return out;
}

/// Normalised moment errors of the exact (noise-free) view from wMc against the exact view from
/// wMcd.
inline servo::MomentErrors exactMoments(const sim::ProjectedFeatureCamera& cam,
                                        const Eigen::Isometry3d& wMcd, const Eigen::Isometry3d& wMc,
                                        const servo::GenericMomentsSettings& s) {
  const auto ref = cam.exactView(wMcd);
  const auto cur = cam.exactView(wMc);
  const auto pairs = servo::matchedPairs(cur.features, ref.features, sim::matchByIdentity(cur, ref),
                                         cam.intrinsics());
  return servo::momentErrors(pairs, s);
}

}  // namespace visnav::testing
