#include "servo_bench_rendered.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <numbers>

#include "osg_render_service.h"
#include "visnav/servo/moments_controller.h"
#include "visnav/sim/free_flying_camera.h"
#include "visnav/vision/feature_extractor.h"
#include "visnav/vision/matcher.h"

namespace visnav::bench {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

nlohmann::json renderedServoTiming(const std::filesystem::path& textureDir, const std::string& kind,
                                   int iterations) {
  nlohmann::json out{{"extractor", kind}, {"image", "640x480 rendered (sim-osg), poster scene"}};
  // world: y up; a 0.6 x 0.4 m photograph centred at (0, 1.35, 2) facing -z, plain room
  sim::World w;
  w.name = "servo timing";
  w.textureDir = textureDir;
  w.floor.colour = {0.45f, 0.45f, 0.45f};
  w.ceiling.colour = {0.85f, 0.85f, 0.85f};
  w.ambient = {0.6f, 0.6f, 0.6f};
  w.lights.push_back({"top", {0, 2.5, 1.0}, {1, 1, 1}, 0.6f});
  sim::Poster p;
  p.a = {-0.3, 2.0};
  p.b = {0.3, 2.0};
  p.bottom = 1.15;
  p.top = 1.55;
  p.material.texture = "poster_astronaut.jpg";
  w.posters.push_back(p);
  std::unique_ptr<sim::RenderBackend> renderer;
  try {
    renderer = simosg::createOsgRenderService(w);
  } catch (const std::exception& e) {
    out["error"] = std::string("renderer: ") + e.what();
    return out;
  }
  geometry::CameraIntrinsics k;
  k.width = 640;
  k.height = 480;
  k.fx = k.fy = 600.0;
  k.cx = 319.5;
  k.cy = 239.5;
  // desired camera 0.5 m in front of the poster, x right, y down (world y up), z towards it
  Eigen::Isometry3d wMcd = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d r;
  r.col(2) = Eigen::Vector3d::UnitZ();
  r.col(1) = -Eigen::Vector3d::UnitY();
  r.col(0) = r.col(1).cross(r.col(2));
  wMcd.linear() = r;
  wMcd.translation() = Eigen::Vector3d(0, 1.35, 1.5);
  const Eigen::Matrix3d rot = (Eigen::AngleAxisd(2 * kDeg, Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(-3 * kDeg, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(8 * kDeg, Eigen::Vector3d::UnitZ()))
                                  .toRotationMatrix();
  sim::FreeFlyingCamera body(sim::displacedCamera(wMcd, {0.02, -0.015, 0.03}, rot));
  vision::FeatureExtractorSettings es;
  es.kind = kind == "orb" ? vision::ExtractorKind::Orb : vision::ExtractorKind::Sift;
  es.maxFeatures = 1000;
  const vision::FeatureExtractor extractor(es);
  const vision::Matcher matcher;
  servo::MomentsController controller(k);
  const auto reference = extractor.extract(renderer->renderPerspective(wMcd, k));
  std::vector<double> render, extract, match, law, cycle;
  int matches = 0;
  for (int i = 0; i < iterations; ++i) {
    auto t0 = std::chrono::steady_clock::now();
    const cv::Mat image = renderer->renderPerspective(body.pose(), k);
    render.push_back(msSince(t0));
    t0 = std::chrono::steady_clock::now();
    const auto current = extractor.extract(image);
    extract.push_back(msSince(t0));
    t0 = std::chrono::steady_clock::now();
    const auto m = matcher.match(current, reference);
    match.push_back(msSince(t0));
    t0 = std::chrono::steady_clock::now();
    const auto outp = controller.compute(current, reference, m);
    law.push_back(msSince(t0));
    cycle.push_back(extract.back() + match.back() + law.back());
    matches += int(m.size());
    body.apply(outp.twist.v, outp.twist.w, 0.04);
  }
  const auto e = sim::taskSpaceError(wMcd, body.pose());
  const auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / double(v.size());
  };
  out["iterations"] = iterations;
  out["reference_features"] = reference.features.size();
  out["mean_matches"] = iterations > 0 ? double(matches) / iterations : 0.0;
  out["ms_per_iteration"] = {{"extraction", mean(extract)},
                             {"matching", mean(match)},
                             {"moments_law", mean(law)},
                             {"cycle", mean(cycle)},
                             {"cycle_median", median(cycle)},
                             {"cycle_max", *std::max_element(cycle.begin(), cycle.end())},
                             {"rendering_not_in_cycle", mean(render)}};
  out["target_ms"] = kind == "orb" ? 33.0 : 66.0;
  out["final_error_mm"] = e.translationNorm() * 1e3;
  out["final_error_deg"] = e.angle() / kDeg;
  return out;
}

}  // namespace visnav::bench
