#pragma once
// Projected-feature camera: 3D augmented features of a scene (a textured poster, a textured
// cuboid) projected through a pinhole with seeded pixel, orientation and scale noise, no
// rendering. For fast statistical servo tests and tuning. It knows the ground-truth pose: it is a
// simulator and lives in core/sim, never in a controller module.

#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <vector>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/vision/augmented_feature.h"
#include "visnav/vision/matcher.h"

namespace visnav::sim {

/// One feature on a scene surface, world frame: position (m), an in-surface unit direction that
/// defines its orientation phi, the outward surface normal and a physical radius (m) that defines
/// its scale sigma = f * radius / depth.
struct SceneFeature {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  Eigen::Vector3d normal = -Eigen::Vector3d::UnitZ();
  double radius = 0.004;
  int id = 0;
};

struct FeatureScene {
  std::vector<SceneFeature> features;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< for distance measurements
  /// A feature seen more obliquely than this from its surface normal is not detected (a SIFT
  /// detector loses a patch to foreshortening near 60°); 90 = every feature facing the camera.
  double maxIncidenceDeg = 90.0;
};

/// A width x height poster in the x-y plane of wMo (centred on its origin), facing -z of O (a
/// camera in front of it looks along +z), `count` features at seeded uniform positions,
/// orientations and radii in [2, 6] mm.
FeatureScene texturedPoster(double width, double height, int count, std::uint64_t seed,
                            const Eigen::Isometry3d& wMo = Eigen::Isometry3d::Identity());

/// A box of `size` (x, y, z extents, m) centred on wMo's origin, `countPerFace` features on each
/// of its six faces (a product box).
FeatureScene texturedCuboid(const Eigen::Vector3d& size, int countPerFace, std::uint64_t seed,
                            const Eigen::Isometry3d& wMo = Eigen::Isometry3d::Identity());

struct FeatureNoise {
  double pixelStd = 0.3;  ///< px, on u and v
  double orientationStdDeg = 1.0;
  double scaleStdRelative = 0.01;  ///< relative noise on sigma
};

/// One image of the scene: the visible features and, per feature, the scene id.
struct ProjectedView {
  vision::FeatureSet features;
  std::vector<int> ids;
};

class ProjectedFeatureCamera {
 public:
  ProjectedFeatureCamera(const geometry::CameraIntrinsics& camera, FeatureScene scene,
                         FeatureNoise noise, std::uint64_t seed);

  /// The features seen from the camera pose wMc (docs/frames.md: x right, y down, z optical
  /// axis): in front of the camera, facing it, inside the image bounds. Noise comes from the
  /// camera's own seeded stream, so a sequence of views is reproducible.
  ProjectedView view(const Eigen::Isometry3d& wMc);
  /// The same without noise (and without drawing from the stream).
  ProjectedView exactView(const Eigen::Isometry3d& wMc) const;

  const FeatureScene& scene() const { return scene_; }
  const geometry::CameraIntrinsics& intrinsics() const { return camera_; }

 private:
  ProjectedView project(const Eigen::Isometry3d& wMc, std::mt19937_64* rng) const;

  geometry::CameraIntrinsics camera_;
  FeatureScene scene_;
  FeatureNoise noise_;
  std::mt19937_64 rng_;
};

/// Matches by scene id (a perfect matcher): query = index in `current`, train = index in
/// `reference`, sorted by query.
std::vector<vision::FeatureMatch> matchByIdentity(const ProjectedView& current,
                                                  const ProjectedView& reference);

}  // namespace visnav::sim
