#pragma once
// Look-then-move on the projected-feature camera (sec. 6.5, issue 8 item 6): a product box with
// reference views on three hemispheres (180, 235, 290 mm), off-grid test views at twelve radii,
// the pose estimators SNN, WANN, FSI and SII (table 6.3), and the move: the open-loop motion to
// a goal view from SII's estimate, finished by local servoing on the goal's reference image,
// against servoing there directly from the start (docs/look-then-move.md).

#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "affine_recognition.h"
#include "visnav/sim/view_hemisphere.h"
#include "visnav/viewgraph/pose_estimation.h"

namespace visnav::bench {

struct PoseSceneSettings {
  std::uint64_t seed = 1;
  Eigen::Vector3d box{0.19, 0.05, 0.045};  ///< m, a product box on the table (z up)
  int featuresPerFace = 300;
  std::vector<double> radii{0.18, 0.235, 0.29};  ///< the reference hemispheres, m
  double gridStepDeg = 10.0;                     ///< rings 9.4° apart: 192 views per hemisphere
  double minElevationDeg = 15.0;
  /// The features' recognition tolerances (transition tilts): SIFT copes with up to about 2
  /// (Morel and Yu, ASIFT, 2009); each feature draws its own from [minTilt, maxTilt].
  double minTilt = 1.05, maxTilt = 2.0;
  /// Relative noise of the keypoint scale sigma (the projected camera's default 1 %; SIFT's
  /// scale repeats less well, hence the bench's sensitivity runs at 5 and 10 %).
  double scaleNoise = 0.01;
};

struct PoseScene {
  PoseSceneSettings settings;
  geometry::CameraIntrinsics camera;
  sim::FeatureScene scene;
  sim::FeatureNoise noise;
  AffineRecognition recognition;
  viewgraph::FeatureMatcher matcher;
  std::vector<viewgraph::ReferenceView> references;
  std::vector<sim::HemispherePose> referencePoses;
};

PoseScene poseScene(const PoseSceneSettings& settings = {});
/// The reference viewpoints: the hemisphere grid of `settings` on every radius, in that order.
std::vector<sim::HemispherePose> poseReferencePoses(const PoseSceneSettings& settings);
/// A reference view's name, e.g. "az 40 el 52 r 235".
std::string poseViewName(const sim::HemispherePose& p);
/// The scene's image from wMc, drawn from `camera`'s noise stream.
viewgraph::ViewImage poseImage(const PoseScene& scene, sim::ProjectedFeatureCamera& camera,
                               const Eigen::Isometry3d& wMc);

struct PoseTestView {
  sim::HemispherePose truth;
  viewgraph::ViewImage image;
};

/// `perRadius` seeded viewpoints at each of `radii` radii evenly from the smallest to the largest
/// reference radius; azimuth uniform, elevation uniform on the sphere within the grid's range.
std::vector<sim::HemispherePose> poseTestPoses(const PoseSceneSettings& settings, int perRadius,
                                               int radii, std::uint64_t seed);
/// The scene's images from poseTestPoses(scene.settings, perRadius, radii, seed).
std::vector<PoseTestView> poseTestViews(const PoseScene& scene, int perRadius, int radii,
                                        std::uint64_t seed);

/// The estimators compared: name -> method and settings.
struct PoseVariant {
  std::string name;
  viewgraph::PoseMethod method;
  viewgraph::PoseEstimationSettings settings;
};
std::vector<PoseVariant> poseVariants();

struct PoseErrors {
  double azimuthDeg = 0.0;      ///< mean |azimuth error|, views with elevation <= 80 deg
  double elevationDeg = 0.0;    ///< mean |elevation error|, all views
  double radiusMm = 0.0;        ///< mean |radius error|, all views
  double greatCircleDeg = 0.0;  ///< mean angle between estimated and true direction
  int views = 0, azimuthViews = 0;
  int interpolated = 0;      ///< views where FSI/SII interpolated (else WANN's estimate)
  int corrected = 0;         ///< views with at least one false-neighbour correction
  int fixedScale = 0;        ///< SII views that took FSI's estimate (too few features on 9 views)
  int rotationReseeded = 0;  ///< views started again by the image rotations
  int directionBlended = 0;  ///< SII views whose direction was blended with FSI's
  double msPerView = 0.0;
};

/// Every variant on every test view (matching once per view).
std::map<std::string, PoseErrors> evaluatePose(
    const viewgraph::PoseEstimator& estimator, const std::vector<PoseTestView>& views,
    const std::vector<PoseVariant>& variants = poseVariants());

/// Every variant on every test view, as JSON keyed by variant name (azimuth_deg, elevation_deg,
/// radius_mm, great_circle_deg, views, azimuth_views, interpolated, corrected, ms_per_view);
/// evaluated in chunks of 56 views, each announced to `progress` ("pose estimation", done, total).
nlohmann::json poseErrorsJson(const viewgraph::PoseEstimator& estimator,
                              const std::vector<PoseTestView>& views,
                              const std::function<void(const std::string&, int, int)>& progress);

struct LookThenMoveRun {
  sim::HemispherePose start, estimate;
  bool converged = false;
  int iterations = -1;  ///< servo iterations to convergence on the goal image
  double residualMm = 0.0, residualDeg = 0.0;    ///< oracle, at the end
  double afterMoveMm = 0.0, afterMoveDeg = 0.0;  ///< oracle, after the open-loop move
  std::string failure;
};

struct LookThenMoveResult {
  LookThenMoveRun lookThenMove, direct;  ///< SII + move + servo; servo from the start
};

/// The goal view of the look-then-move runs: azimuth 0, the ring nearest 50° of elevation, on
/// the middle reference radius (-1 when the grid has none).
int lookThenMoveGoal(const PoseScene& scene);

/// From `start` (upright, looking at the centre) to reference view `goal`: SII's estimate, the
/// open-loop move and local servoing, and servoing from the start directly.
LookThenMoveResult runLookThenMove(const PoseScene& scene,
                                   const viewgraph::PoseEstimator& estimator,
                                   const sim::HemispherePose& start, int goal, std::uint64_t seed,
                                   int maxIterations = 600);

struct PoseBenchOptions {
  std::uint64_t seed = 1;
  int viewsPerRadius = 56;
  int testRadii = 12;
  int lookThenMoveStarts = 4;
  /// The keypoint-scale noises of the sensitivity runs (`scale_noise` in the JSON: SII with and
  /// without the radius from the features' scale); empty: none.
  std::vector<double> scaleNoiseSensitivity{0.05, 0.10};
  std::function<void(const std::string&, int, int)> progress;
};

/// The `pose` object: per variant of poseVariants() (snn, wann, fsi, sii and the sii_* controls)
/// azimuth_deg, elevation_deg, radius_mm, great_circle_deg, ...; the scene; look_then_move.
nlohmann::json runPoseEstimationBench(const PoseBenchOptions& options);
/// Misses of `pose`'s SII against a bar (azimuth, elevation, radius) and SII no better than SNN
/// in direction, each naming `part` ("pose.sii.elevation_deg 0.270 > 0.260").
std::vector<std::string> siiBarMisses(const nlohmann::json& pose, const std::string& part,
                                      double azimuthDeg, double elevationDeg, double radiusMm);
/// Misses against issue 8's bar (SII with correction <= 0.82 deg azimuth, 0.26 deg elevation,
/// 20 mm radius) and the look-then-move runs; empty when every target is met.
std::vector<std::string> checkPose(const nlohmann::json& pose);

}  // namespace visnav::bench
