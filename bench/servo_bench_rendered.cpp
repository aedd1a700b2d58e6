#include "servo_bench_rendered.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <numbers>
#include <opencv2/core/utility.hpp>

#include "bench_clock.h"
#include "bench_statistics.h"
#include "osg_render_service.h"
#include "visnav/servo/moments_controller.h"
#include "visnav/sim/free_flying_camera.h"
#include "visnav/vision/feature_extractor.h"
#include "visnav/vision/matcher.h"

namespace visnav::bench {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / double(v.size());
}

/// y up; a 0.6 x 0.4 m photograph centred at (0, 1.35, 2) facing -z, plain room.
sim::World posterWorld(const std::filesystem::path& textureDir) {
  sim::World w;
  w.name = "servo rendered";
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
  return w;
}

}  // namespace

nlohmann::json renderedServoRun(const std::filesystem::path& textureDir,
                                const RenderedServoSettings& rs) {
  nlohmann::json out{
      {"extractor", rs.kind},
      {"image", "640x480 rendered (sim-osg), poster scene"},
      {"max_features", rs.maxFeatures},
      {"opencv_threads", cv::getNumThreads()},
      {"dofs", rs.dofs},
      {"depth_moment", rs.depth == servo::DepthMoment::MeanScale ? "mean_scale (eq. 5.6)"
                                                                 : "mean_distance (f_zd, eq. 5.7)"},
      {"start_offset_m", {rs.offset.x(), rs.offset.y(), rs.offset.z()}},
      {"start_rotation_deg", {rs.rotationDeg.x(), rs.rotationDeg.y(), rs.rotationDeg.z()}}};
  std::unique_ptr<sim::RenderBackend> renderer;
  try {
    renderer = simosg::createOsgRenderService(posterWorld(textureDir));
  } catch (const std::exception& e) {
    out["error"] = std::string("renderer: ") + e.what();
    return out;
  }
  const auto k = geometry::CameraIntrinsics::centred(640, 480, 600.0);
  // desired camera 0.5 m in front of the poster, x right, y down (world y up), z towards it
  Eigen::Isometry3d wMcd = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d r;
  r.col(2) = Eigen::Vector3d::UnitZ();
  r.col(1) = -Eigen::Vector3d::UnitY();
  r.col(0) = r.col(1).cross(r.col(2));
  wMcd.linear() = r;
  wMcd.translation() = Eigen::Vector3d(0, 1.35, 1.5);
  const Eigen::Matrix3d rot =
      (Eigen::AngleAxisd(rs.rotationDeg.x() * kDeg, Eigen::Vector3d::UnitX()) *
       Eigen::AngleAxisd(rs.rotationDeg.y() * kDeg, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(rs.rotationDeg.z() * kDeg, Eigen::Vector3d::UnitZ()))
          .toRotationMatrix();
  sim::FreeFlyingCamera body(sim::displacedCamera(wMcd, rs.offset, rot));
  vision::FeatureExtractorSettings es;
  es.kind = rs.kind == "orb" ? vision::ExtractorKind::Orb : vision::ExtractorKind::Sift;
  es.maxFeatures = rs.maxFeatures;
  const vision::FeatureExtractor extractor(es);
  const vision::Matcher matcher;
  servo::MomentsControllerSettings cs;
  cs.moments.dofs = rs.dofs == 4 ? servo::MomentDofs::Four : servo::MomentDofs::Six;
  cs.moments.depth = rs.depth;
  cs.gains.kp = rs.kp;
  servo::MomentsController controller(k, cs);
  const auto reference = extractor.extract(renderer->renderPerspective(wMcd, k));
  std::vector<double> render, extract, match, law, cycle;
  std::vector<std::array<double, 6>> task;  // x, y, z mm; rotation about x, y, z deg
  int matches = 0, converged = -1;
  for (int i = 0; i < rs.iterations; ++i) {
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
    if (outp.state == servo::ServoState::Converged && converged < 0) converged = i;
    const auto e = sim::taskSpaceError(wMcd, body.pose());  // oracle, for reporting only
    task.push_back({e.translation.x() * 1e3, e.translation.y() * 1e3, e.translation.z() * 1e3,
                    e.rotation.x() / kDeg, e.rotation.y() / kDeg, e.rotation.z() / kDeg});
    body.apply(outp.twist.v, outp.twist.w, 0.04);
  }
  const auto e = sim::taskSpaceError(wMcd, body.pose());
  out["iterations"] = rs.iterations;
  out["reference_features"] = reference.features.size();
  out["mean_matches"] = rs.iterations > 0 ? double(matches) / rs.iterations : 0.0;
  out["ms_per_iteration"] = {
      {"extraction", mean(extract)},
      {"matching", mean(match)},
      {"moments_law", mean(law)},
      {"cycle", mean(cycle)},
      {"cycle_median", median(cycle)},
      {"cycle_max", cycle.empty() ? 0.0 : *std::max_element(cycle.begin(), cycle.end())},
      {"rendering_not_in_cycle", mean(render)}};
  out["target_ms"] = rs.kind == "orb" ? 33.0 : 66.0;
  out["final_error_mm"] = e.translationNorm() * 1e3;
  out["final_error_deg"] = e.angle() / kDeg;
  out["controller_converged_at"] = converged;
  // signed per-axis residual: median over the last window (a bias shows as a non-zero median)
  const int w = std::min<int>(rs.residualWindow, int(task.size()));
  nlohmann::json res = nlohmann::json::object();
  const char* names[6] = {"x_mm", "y_mm", "z_mm", "rx_deg", "ry_deg", "rz_deg"};
  for (int a = 0; a < 6; ++a) {
    std::vector<double> v;
    for (int i = int(task.size()) - w; i < int(task.size()); ++i) v.push_back(task[i][a]);
    res[names[a]] = median(v);
  }
  out["residual_median_last"] = w;
  out["residual"] = res;
  return out;
}

nlohmann::json renderedServoTiming(const std::filesystem::path& textureDir, const std::string& kind,
                                   int iterations, int maxFeatures) {
  RenderedServoSettings s;
  s.kind = kind;
  s.iterations = iterations;
  s.maxFeatures = maxFeatures;
  return renderedServoRun(textureDir, s);
}

nlohmann::json renderedDepthMomentComparison(const std::filesystem::path& textureDir,
                                             const std::string& kind, int iterations,
                                             int maxFeatures) {
  struct Case {
    const char* name;
    int dofs;
    Eigen::Vector3d offset, rotationDeg;
    std::array<double, 6> kp;
  };
  // thesis-4dof.json's start and gains (kz 1.0); a 6-DOF start of 20-30 mm and 2-8 deg (the
  // timing run's). thesis-6dof.json's start (half the poster out of view, 30 deg tilts) leaves
  // ~20 ORB matches and diverges with either moment, so it does not compare them.
  const std::vector<Case> cases{
      {"thesis-4dof", 4, {0.02, 0.0, -0.04}, {0, 0, 25}, {2.5, 2.5, 1.0, 0, 0, 5.0}},
      {"6dof-small", 6, {0.02, -0.015, 0.03}, {2, -3, 8}, {2.5, 2.5, 2.5, 5, 5, 5}}};
  nlohmann::json out = nlohmann::json::object();
  for (const auto& c : cases)
    for (auto depth : {servo::DepthMoment::MeanScale, servo::DepthMoment::MeanDistance}) {
      RenderedServoSettings s;
      s.kind = kind;
      s.iterations = iterations;
      s.maxFeatures = maxFeatures;
      s.depth = depth;
      s.dofs = c.dofs;
      s.offset = c.offset;
      s.rotationDeg = c.rotationDeg;
      s.kp = c.kp;
      out[c.name][depth == servo::DepthMoment::MeanScale ? "f_z" : "f_zd"] =
          renderedServoRun(textureDir, s);
    }
  return out;
}

}  // namespace visnav::bench
