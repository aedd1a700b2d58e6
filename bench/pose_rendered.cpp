#include "pose_rendered.h"

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>

#include "look_then_move.h"
#include "osg_render_service.h"
#include "visnav/vision/feature_extractor.h"

namespace visnav::bench {

namespace {

/// The object frame (z up, the can's centre at the origin) in the render world (y up): x stays,
/// the object's z is the world's y, its y the world's -z.
Eigen::Isometry3d worldFromObject(double canHeight) {
  Eigen::Isometry3d wMo = Eigen::Isometry3d::Identity();
  wMo.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  wMo.translation() = Eigen::Vector3d(0, 0.5 * canHeight, 0);
  return wMo;
}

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

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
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
  const Eigen::Isometry3d wMo = worldFromObject(rs.canHeight);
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
  std::vector<sim::HemispherePose> grid;
  for (const double radius : ss.radii)
    for (const auto& p : sim::hemisphereGrid(radius, ss.gridStepDeg, ss.minElevationDeg))
      grid.push_back(p);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (i % 32 == 0) progress("rendered reference views", int(i), int(grid.size()));
    const auto& p = grid[i];
    viewgraph::ReferenceView v;
    char name[64];
    std::snprintf(name, sizeof name, "az %.0f el %.0f r %.0f", p.azimuthDeg, p.elevationDeg,
                  1000.0 * p.radius);
    v.name = name;
    v.pose = sim::hemisphereCamera(p);  // object frame, as the estimator wants
    v.image = image(p);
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
  std::vector<std::string> misses;
  if (pose.contains("error")) return {"pose_rendered: " + pose["error"].get<std::string>()};
  const auto bar = [&](const char* key, double limit) {
    if (!pose.contains("sii") || !pose["sii"].contains(key)) {
      misses.push_back(std::string("pose_rendered.sii.") + key + " missing");
      return;
    }
    const double v = pose["sii"][key].get<double>();
    if (!(v <= limit)) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "pose_rendered.sii.%s %.3f > %.3f", key, v, limit);
      misses.emplace_back(buf);
    }
  };
  bar("azimuth_deg", 1.3);
  bar("elevation_deg", 1.0);
  bar("radius_mm", 39.0);
  if (pose.contains("sii") && pose.contains("snn") &&
      !(pose["sii"]["great_circle_deg"].get<double>() <
        pose["snn"]["great_circle_deg"].get<double>()))
    misses.push_back("pose_rendered: SII's direction is no better than SNN's");
  return misses;
}

}  // namespace visnav::bench
