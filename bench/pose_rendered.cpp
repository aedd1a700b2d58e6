#include "pose_rendered.h"

#include <chrono>
#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>

#include "bench_clock.h"
#include "look_then_move.h"
#include "osg_render_service.h"
#include "visnav/vision/feature_extractor.h"
#include "z_up_frame.h"

namespace visnav::bench {

namespace {

/// A can with `texture` wrapped once around it (and on its lid), on a plain grey floor, lit from
/// above; nothing else in the room carries texture.
sim::World canWorld(const std::filesystem::path& textureDir, const RenderedPoseSettings& s) {
  sim::World w;
  w.name = "pose rendered";
  w.textureDir = textureDir;
  w.floor.colour = {0.45f, 0.45f, 0.45f};
  w.ceiling.colour = {0.85f, 0.85f, 0.85f};
  w.ambient = {0.7f, 0.7f, 0.7f};
  w.lights.push_back({"top", {0.3, 1.5, 0.4}, {1, 1, 1}, 0.5f});
  sim::Cylinder can;
  can.name = "can";
  can.centre = {0.0, 0.0};
  can.radius = s.canRadius;
  can.height = s.canHeight;
  can.material.texture = s.texture;
  w.cylinders.push_back(can);
  return w;
}

}  // namespace

nlohmann::json runRenderedPoseBench(const std::filesystem::path& textureDir,
                                    const RenderedPoseSettings& rs) {
  const auto progress = [&](const std::string& stage, int done, int total) {
    if (rs.progress) rs.progress(stage, done, total);
  };
  PoseSceneSettings ss;  // the projected bench's grid and radii
  ss.seed = rs.seed;
  nlohmann::json out;
  std::unique_ptr<sim::RenderBackend> renderer;
  try {
    renderer = simosg::createOsgRenderService(canWorld(textureDir, rs));
  } catch (const std::exception& e) {
    out["error"] = std::string("renderer: ") + e.what();
    return out;
  }
  const auto k = geometry::CameraIntrinsics::centred(640, 480, 350.0);
  vision::FeatureExtractorSettings es;
  es.kind = rs.kind == "sift" ? vision::ExtractorKind::Sift : vision::ExtractorKind::Orb;
  es.maxFeatures = rs.maxFeatures;
  const vision::FeatureExtractor extractor(es);
  // The object frame (z up) has its origin at the can's centre.
  const Eigen::Isometry3d wMo = worldFromZUp(Eigen::Vector3d(0, 0.5 * rs.canHeight, 0));
  double renderMs = 0.0, extractMs = 0.0;
  int images = 0, features = 0;
  const auto image = [&](const sim::HemispherePose& p) {
    auto t0 = std::chrono::steady_clock::now();
    const cv::Mat frame = renderer->renderPerspective(wMo * sim::hemisphereCamera(p), k);
    renderMs += msSince(t0);
    t0 = std::chrono::steady_clock::now();
    viewgraph::ViewImage v;
    v.features = extractor.extract(frame);
    extractMs += msSince(t0);
    ++images, features += int(v.features.size());
    return v;
  };
  std::vector<viewgraph::ReferenceView> references;
  const auto grid = poseReferencePoses(ss);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (i % 32 == 0) progress("rendered reference views", int(i), int(grid.size()));
    viewgraph::ReferenceView v;
    v.name = poseViewName(grid[i]);
    v.pose = sim::hemisphereCamera(grid[i]);  // object frame, as the estimator wants
    v.image = image(grid[i]);
    references.push_back(std::move(v));
  }
  const int referenceFeatures = features;
  const viewgraph::PoseEstimator estimator(std::move(references), viewgraph::descriptorMatcher());
  const auto poses = poseTestPoses(ss, rs.viewsPerRadius, rs.testRadii, rs.seed + 100);
  std::vector<PoseTestView> views;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (i % 32 == 0) progress("rendered test views", int(i), int(poses.size()));
    views.push_back({poses[i], image(poses[i])});
  }
  out = poseErrorsJson(estimator, views, rs.progress);
  out["scene"] = {
      {"object", "can"},
      {"can_radius_m", rs.canRadius},
      {"can_height_m", rs.canHeight},
      {"texture", rs.texture},
      {"image", "640x480 rendered (sim-osg), f 350 px"},
      {"extractor", rs.kind},
      {"max_features", rs.maxFeatures},
      {"matcher", "brute force, ratio 0.8"},
      {"opencv_threads", cv::getNumThreads()},
      {"reference_views", grid.size()},
      {"test_views", views.size()},
      {"grid_step_deg", ss.gridStepDeg},
      {"min_elevation_deg", ss.minElevationDeg},
      {"mean_features_reference",
       grid.empty() ? 0.0 : double(referenceFeatures) / double(grid.size())},
      {"mean_features_test",
       views.empty() ? 0.0 : double(features - referenceFeatures) / double(views.size())},
      {"ms_per_render", images ? renderMs / images : 0.0},
      {"ms_per_extraction", images ? extractMs / images : 0.0}};
  return out;
}

std::vector<std::string> checkRenderedPose(const nlohmann::json& pose) {
  if (pose.contains("error")) return {"pose_rendered: " + pose["error"].get<std::string>()};
  return siiBarMisses(pose, "pose_rendered", 1.3, 1.0, 39.0);
}

}  // namespace visnav::bench
