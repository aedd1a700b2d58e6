#pragma once
// The scenes of global servoing on the projected-feature camera (issue 8, docs/viewgraph.md):
// the scene, its reference views (captured with the camera's noise, with their capture poses),
// the goal view, the start pose, and how training runs draw their starts. What is ground truth
// here (poses, which views lie over an ocean) stays on this side: the controllers get images.

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/servo/generic_moments.h"
#include "visnav/servo/moments_controller.h"
#include "visnav/sim/camera_carrier.h"
#include "visnav/sim/projected_feature_camera.h"
#include "visnav/viewgraph/cost_model.h"
#include "visnav/viewgraph/reference_view_graph.h"

namespace visnav::bench {

/// What a run's camera delivers at a pose (wMc in the scene's frame).
struct ViewCamera {
  std::function<viewgraph::ViewImage(const Eigen::Isometry3d&)> view;  ///< with the camera's noise
  /// Without noise (where a start is checked for enough shared features).
  std::function<viewgraph::ViewImage(const Eigen::Isometry3d&)> exactView;
};

struct ViewGraphScenario {
  std::string name;
  geometry::CameraIntrinsics camera;
  sim::FeatureScene scene;
  sim::FeatureNoise noise;
  std::vector<viewgraph::ReferenceView> views;  ///< images and capture poses
  std::vector<bool> sparse;  ///< per view: over a sparse region (the globe's oceans, the sky)
  int goal = -1;
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  /// A training start near view v (within about one grid step of it).
  std::function<Eigen::Isometry3d(int view, std::mt19937_64&)> trainingStart;
  /// Recorded training runs of the bench's cost model (the issue asks for 150 or more).
  int trainingRuns = 150;
  /// The camera of a run whose noise stream is `seed`. Empty: the projected-feature camera on
  /// `scene` with `noise`, its features labelled by scene point; a rendered scene sets it (and
  /// `matcher` to descriptor matching).
  std::function<ViewCamera(std::uint64_t seed)> imaging;
  viewgraph::FeatureMatcher matcher = viewgraph::labelMatcher();
  /// The local controller of every run (training, graph edges, the strategies). A rendered scene
  /// takes the mean pair distance for depth: ORB's keypoint size is its pyramid level, so the
  /// mean scale stops the loop about 19 mm short of the rendered globe's goal.
  servo::MomentsControllerSettings controller;
  /// What carries the camera, placed at a start pose (empty: the free-flying camera).
  std::function<std::unique_ptr<sim::CameraCarrier>(const Eigen::Isometry3d& start)> carrier;
};

/// The scenario's carrier with its camera at `start`.
std::unique_ptr<sim::CameraCarrier> carrierAt(const ViewGraphScenario& scenario,
                                              const Eigen::Isometry3d& start);

/// Sec. 6.4.1: the globe (radius 0.3 m), reference views 0.45 m from its centre every 15° of
/// latitude (75° N - 75° S) and 20° of longitude, one above the south pole (the goal); the start
/// above 80° N 180° E, so the geometric route crosses the Pacific.
/// `distance`: the views' and the start's distance from the centre (m).
ViewGraphScenario globeScenario(std::uint64_t seed = 1, double distance = 0.45);

/// Sec. 6.4.2: the camera on the axis of a semi-cylinder (radius 0.5 m) whose wall carries a
/// panorama band between a sparse sky band and a ground band; 15 x 6 reference views 10° of
/// azimuth (-70° to 70°) and 5 cm of height (0 to 0.25 m) apart. Start near the top-left view,
/// goal the top-right one: the direct row looks at the sky for a third of its image.
ViewGraphScenario cylinderScenario(std::uint64_t seed = 1);

/// Sec. 6.4.3: a product box (6 x 16 x 4.5 cm, 400 features a face) on a table and the camera
/// on the 6-DOF arm ("arm6", its home 45° above the box); 49 reference views 0.25 m from the
/// box's centre on the hemisphere (rings every 22.5° of elevation from 0°, staggered, and the
/// top view). Start beside the box (elevation 4°), goal the top view: the route climbs about 90°
/// of elevation over the box's edge.
ViewGraphScenario cuboidScenario(std::uint64_t seed = 1);

/// "globe", "cylinder" or "cuboid" (std::invalid_argument naming the known ones otherwise).
ViewGraphScenario scenarioByName(const std::string& name, std::uint64_t seed = 1);

/// The index of the view called `name`, -1 when there is none.
int viewNamed(const ViewGraphScenario& scenario, const std::string& name);

/// The scenario's camera for noise stream `seed` (`imaging`, or the projected-feature camera).
ViewCamera viewCamera(const ViewGraphScenario& scenario, std::uint64_t seed);
/// The scene's projected view as global servoing sees it (features labelled by scene point).
viewgraph::ViewImage viewImage(const sim::ProjectedView& view);

/// The moment settings of the local controller (servo::MomentsController on the scene's camera).
servo::GenericMomentsSettings momentSettings(const ViewGraphScenario& scenario);

/// The views' graph: edges where two views share >= 5 features, costed by the cost model.
viewgraph::ReferenceViewGraph viewGraph(const ViewGraphScenario& scenario,
                                        const viewgraph::CostModel& model);

}  // namespace visnav::bench
