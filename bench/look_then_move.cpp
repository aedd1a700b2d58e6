#include "look_then_move.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>

#include "visnav/servo/moments_controller.h"
#include "visnav/sim/free_flying_camera.h"

namespace visnav::bench {

namespace {

constexpr double kDt = 0.04;                // s per servo iteration (Local servoing's protocol)
constexpr double kAzimuthPoleLimit = 80.0;  // deg: above it the azimuth error is not averaged

sim::HemispherePose toHemisphere(const viewgraph::Viewpoint& v) {
  return {v.azimuthDeg, v.elevationDeg, v.radius};
}

/// Local servoing of `body` on the goal image until the moments controller converges.
LookThenMoveRun servoToGoal(const PoseScene& s, sim::ProjectedFeatureCamera& camera,
                            sim::FreeFlyingCamera& body, int goal, int maxIterations) {
  LookThenMoveRun r;
  servo::MomentsController controller(s.camera);
  const auto& reference = s.references[std::size_t(goal)].image;
  int holding = 0;
  for (int i = 0; i < maxIterations; ++i) {
    const auto current = poseImage(s, camera, body.pose());
    const auto out =
        controller.compute(current.features, reference.features, s.matcher(current, reference));
    if (out.state == servo::ServoState::Converged) {
      r.converged = true;
      r.iterations = i + 1;
      break;
    }
    if (out.state == servo::ServoState::HoldingStill && ++holding >= 25) {
      r.failure = "holding still: " + out.reason;
      break;
    }
    body.apply(out.twist.v, out.twist.w, kDt);
  }
  if (!r.converged && r.failure.empty())
    r.failure = "not converged within " + std::to_string(maxIterations) + " iterations";
  const auto e = sim::taskSpaceError(*s.references[std::size_t(goal)].pose, body.pose());
  r.residualMm = 1000.0 * e.translationNorm();
  r.residualDeg = e.angle() * 180.0 / std::numbers::pi;
  return r;
}

nlohmann::json toJson(const LookThenMoveRun& r) {
  nlohmann::json j{{"converged", r.converged},
                   {"iterations", r.iterations},
                   {"residual_mm", r.residualMm},
                   {"residual_deg", r.residualDeg}};
  if (!r.failure.empty()) j["failure"] = r.failure;
  return j;
}

nlohmann::json toJson(const sim::HemispherePose& p) {
  return {{"azimuth_deg", p.azimuthDeg},
          {"elevation_deg", p.elevationDeg},
          {"radius_mm", 1000.0 * p.radius}};
}

}  // namespace

PoseScene poseScene(const PoseSceneSettings& settings) {
  PoseScene s;
  s.settings = settings;
  s.camera = geometry::CameraIntrinsics::centred(640, 480, 350.0);
  s.scene = sim::texturedCuboid(settings.box, settings.featuresPerFace, settings.seed);
  s.noise.pixelStd = 0.3;
  s.noise.scaleStdRelative = settings.scaleNoise;
  s.recognition =
      affineRecognition(s.scene, settings.minTilt, settings.maxTilt, settings.seed + 17);
  s.matcher = affineRecognitionMatcher(int(s.recognition.tolerance.size()));
  sim::ProjectedFeatureCamera capture(s.camera, s.scene, s.noise, settings.seed + 1000);
  for (const auto& p : poseReferencePoses(settings)) {
    viewgraph::ReferenceView v;
    v.name = poseViewName(p);
    v.pose = sim::hemisphereCamera(p);
    v.image = poseImage(s, capture, *v.pose);
    s.references.push_back(std::move(v));
    s.referencePoses.push_back(p);
  }
  return s;
}

std::vector<sim::HemispherePose> poseReferencePoses(const PoseSceneSettings& settings) {
  std::vector<sim::HemispherePose> out;
  for (const double radius : settings.radii)
    for (const auto& p :
         sim::hemisphereGrid(radius, settings.gridStepDeg, settings.minElevationDeg))
      out.push_back(p);
  return out;
}

std::string poseViewName(const sim::HemispherePose& p) {
  char name[64];
  std::snprintf(name, sizeof name, "az %.0f el %.0f r %.0f", p.azimuthDeg, p.elevationDeg,
                1000.0 * p.radius);
  return name;
}

viewgraph::ViewImage poseImage(const PoseScene& s, sim::ProjectedFeatureCamera& camera,
                               const Eigen::Isometry3d& wMc) {
  return recognitionImage(camera.view(wMc), s.scene, s.recognition, s.camera, wMc);
}

std::vector<sim::HemispherePose> poseTestPoses(const PoseSceneSettings& settings, int perRadius,
                                               int radii, std::uint64_t seed) {
  std::vector<sim::HemispherePose> out;
  std::mt19937_64 rng(seed);
  const double sinMin = std::sin(settings.minElevationDeg * std::numbers::pi / 180.0);
  std::uniform_real_distribution<double> az(-180.0, 180.0), sinEl(sinMin, 1.0);
  const double r0 = settings.radii.front(), r1 = settings.radii.back();
  for (int k = 0; k < radii; ++k) {
    const double r = radii > 1 ? r0 + (r1 - r0) * k / (radii - 1) : 0.5 * (r0 + r1);
    for (int i = 0; i < perRadius; ++i) {
      sim::HemispherePose p;
      p.azimuthDeg = az(rng);
      p.elevationDeg = std::asin(sinEl(rng)) * 180.0 / std::numbers::pi;
      p.radius = r;
      out.push_back(p);
    }
  }
  return out;
}

std::vector<PoseTestView> poseTestViews(const PoseScene& s, int perRadius, int radii,
                                        std::uint64_t seed) {
  std::vector<PoseTestView> out;
  sim::ProjectedFeatureCamera camera(s.camera, s.scene, s.noise, seed + 77);
  for (const auto& p : poseTestPoses(s.settings, perRadius, radii, seed))
    out.push_back({p, poseImage(s, camera, sim::hemisphereCamera(p))});
  return out;
}

std::vector<PoseVariant> poseVariants() {
  using viewgraph::PoseMethod;
  viewgraph::PoseEstimationSettings plain, noCorrection, noM, siiAlone, fewTriangles, equal,
      exponential, quadratic, anyRadius, anglesOnly, noRotation, ownDirection;
  noCorrection.falseNeighbourCorrection = false;
  noM.robust = false;
  siiAlone.fixedScaleFallback = false;  // the thesis's SII alone: any fit from 3 triangles on
  siiAlone.minScaleInvariantTriangles = siiAlone.minTriangles;
  fewTriangles.minScaleInvariantTriangles = fewTriangles.minTriangles;  // SII's own 3..9 too
  equal.weightByAngleVariance = false;  // every triangle the same, the thesis's
  exponential.radiusModel = viewgraph::RadiusModel::Exponential;  // the thesis's m exp(b r)
  quadratic.radiusModel = viewgraph::RadiusModel::InverseQuadratic;
  anyRadius.requireObservableRadius = false;   // SII's fit counts however loose its radius
  anglesOnly.radiusFromFeatureScale = false;   // the radius from the angles alone, the thesis's
  noRotation.rotationConsistency = false;      // the interior angles alone decide, the thesis's
  ownDirection.blendDirectionWithFsi = false;  // SII's own fit's direction however loose
  return {{"snn", PoseMethod::Snn, plain},
          {"wann", PoseMethod::Wann, plain},
          {"fsi", PoseMethod::Fsi, plain},
          {"sii", PoseMethod::Sii, plain},
          {"sii_no_correction", PoseMethod::Sii, noCorrection},
          {"sii_no_m_estimator", PoseMethod::Sii, noM},
          {"sii_no_fsi_fallback", PoseMethod::Sii, siiAlone},
          {"sii_few_triangles", PoseMethod::Sii, fewTriangles},
          {"sii_equal_weights", PoseMethod::Sii, equal},
          {"sii_exponential_radius", PoseMethod::Sii, exponential},
          {"sii_inverse_quadratic", PoseMethod::Sii, quadratic},
          {"sii_unobserved_radius", PoseMethod::Sii, anyRadius},
          {"sii_angles_only", PoseMethod::Sii, anglesOnly},
          {"fsi_no_rotation_check", PoseMethod::Fsi, noRotation},
          {"sii_no_rotation_check", PoseMethod::Sii, noRotation},
          {"sii_own_direction", PoseMethod::Sii, ownDirection}};
}

std::map<std::string, PoseErrors> evaluatePose(const viewgraph::PoseEstimator& estimator,
                                               const std::vector<PoseTestView>& views,
                                               const std::vector<PoseVariant>& variants) {
  std::map<std::string, PoseErrors> out;
  std::map<std::string, double> ms;
  double matchMs = 0.0;
  for (const auto& v : views) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto m = estimator.match(v.image);
    matchMs +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    for (const auto& variant : variants) {
      const auto t1 = std::chrono::steady_clock::now();
      const auto e = estimator.estimate(v.image, m, variant.method, variant.settings);
      ms[variant.name] +=
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
      auto& r = out[variant.name];
      const auto est = toHemisphere(e.viewpoint);
      ++r.views;
      if (v.truth.elevationDeg <= kAzimuthPoleLimit) {
        r.azimuthDeg +=
            std::abs(viewgraph::azimuthDifferenceDeg(est.azimuthDeg, v.truth.azimuthDeg));
        ++r.azimuthViews;
      }
      r.elevationDeg += std::abs(est.elevationDeg - v.truth.elevationDeg);
      r.radiusMm += 1000.0 * std::abs(est.radius - v.truth.radius);
      r.greatCircleDeg += sim::hemisphereAngleDeg(est, v.truth);
      r.interpolated += e.interpolated ? 1 : 0;
      r.corrected += e.corrections > 0 ? 1 : 0;
      r.fixedScale += e.fixedScale ? 1 : 0;
      r.rotationReseeded += e.rotationReseeded ? 1 : 0;
      r.directionBlended += e.directionBlended ? 1 : 0;
    }
  }
  for (auto& [name, r] : out) {
    if (r.azimuthViews > 0) r.azimuthDeg /= r.azimuthViews;
    if (r.views > 0) {
      r.elevationDeg /= r.views, r.radiusMm /= r.views, r.greatCircleDeg /= r.views;
      r.msPerView = (ms[name] + matchMs) / r.views;
    }
  }
  return out;
}

nlohmann::json poseErrorsJson(const viewgraph::PoseEstimator& estimator,
                              const std::vector<PoseTestView>& views,
                              const std::function<void(const std::string&, int, int)>& progress) {
  nlohmann::json pose = nlohmann::json::object();
  std::vector<PoseTestView> chunk;
  // Evaluate in chunks for the progress display; the means are weighted back together.
  std::map<std::string, PoseErrors> sum;
  for (std::size_t i = 0; i < views.size(); i += 56) {
    if (progress) progress("pose estimation", int(i), int(views.size()));
    chunk.assign(views.begin() + std::ptrdiff_t(i),
                 views.begin() + std::ptrdiff_t(std::min(views.size(), i + 56)));
    for (const auto& [name, e] : evaluatePose(estimator, chunk)) {
      auto& t = sum[name];
      t.azimuthDeg += e.azimuthDeg * e.azimuthViews;
      t.elevationDeg += e.elevationDeg * e.views, t.radiusMm += e.radiusMm * e.views;
      t.greatCircleDeg += e.greatCircleDeg * e.views, t.msPerView += e.msPerView * e.views;
      t.views += e.views, t.azimuthViews += e.azimuthViews;
      t.interpolated += e.interpolated, t.corrected += e.corrected, t.fixedScale += e.fixedScale;
      t.rotationReseeded += e.rotationReseeded;
      t.directionBlended += e.directionBlended;
    }
  }
  for (auto& [name, t] : sum) {
    if (t.azimuthViews > 0) t.azimuthDeg /= t.azimuthViews;
    if (t.views > 0)
      t.elevationDeg /= t.views, t.radiusMm /= t.views, t.greatCircleDeg /= t.views,
          t.msPerView /= t.views;
    pose[name] = {{"azimuth_deg", t.azimuthDeg},
                  {"elevation_deg", t.elevationDeg},
                  {"radius_mm", t.radiusMm},
                  {"great_circle_deg", t.greatCircleDeg},
                  {"views", t.views},
                  {"azimuth_views", t.azimuthViews},
                  {"interpolated", t.interpolated},
                  {"corrected", t.corrected},
                  {"fixed_scale", t.fixedScale},
                  {"rotation_reseeded", t.rotationReseeded},
                  {"direction_blended", t.directionBlended},
                  {"ms_per_view", t.msPerView}};
  }
  return pose;
}

int lookThenMoveGoal(const PoseScene& scene) {
  int goal = -1;
  double nearest = 1e9;
  const double middle = scene.settings.radii[scene.settings.radii.size() / 2];
  for (std::size_t v = 0; v < scene.referencePoses.size(); ++v) {
    const auto& p = scene.referencePoses[v];
    if (std::abs(p.radius - middle) < 1e-9 && std::abs(p.azimuthDeg) < 1e-9 &&
        std::abs(p.elevationDeg - 50.0) < nearest) {
      nearest = std::abs(p.elevationDeg - 50.0);
      goal = int(v);
    }
  }
  return goal;
}

LookThenMoveResult runLookThenMove(const PoseScene& s, const viewgraph::PoseEstimator& estimator,
                                   const sim::HemispherePose& start, int goal, std::uint64_t seed,
                                   int maxIterations) {
  LookThenMoveResult out;
  const Eigen::Isometry3d wMs = sim::hemisphereCamera(start);
  const Eigen::Isometry3d& wMg = *s.references[std::size_t(goal)].pose;
  {
    // Look: SII's viewpoint, the camera upright and centred on the object (gaze control).
    sim::ProjectedFeatureCamera camera(s.camera, s.scene, s.noise, seed);
    const auto e = estimator.estimate(poseImage(s, camera, wMs), viewgraph::PoseMethod::Sii);
    auto& r = out.lookThenMove;
    r.start = start;
    r.estimate = toHemisphere(e.viewpoint);
    // Move: the goal relative to the estimated camera, applied open loop to the true camera.
    const Eigen::Isometry3d cMg = sim::hemisphereCamera(r.estimate).inverse() * wMg;
    sim::FreeFlyingCamera body(wMs * cMg);
    const auto moved = sim::taskSpaceError(wMg, body.pose());
    const auto servoed = servoToGoal(s, camera, body, goal, maxIterations);
    r.converged = servoed.converged, r.iterations = servoed.iterations;
    r.residualMm = servoed.residualMm, r.residualDeg = servoed.residualDeg;
    r.failure = servoed.failure;
    r.afterMoveMm = 1000.0 * moved.translationNorm();
    r.afterMoveDeg = moved.angle() * 180.0 / std::numbers::pi;
  }
  {
    sim::ProjectedFeatureCamera camera(s.camera, s.scene, s.noise, seed);
    sim::FreeFlyingCamera body(wMs);
    const auto before = sim::taskSpaceError(wMg, wMs);
    out.direct = servoToGoal(s, camera, body, goal, maxIterations);
    out.direct.start = start;
    out.direct.afterMoveMm = 1000.0 * before.translationNorm();
    out.direct.afterMoveDeg = before.angle() * 180.0 / std::numbers::pi;
  }
  return out;
}

nlohmann::json runPoseEstimationBench(const PoseBenchOptions& o) {
  const auto progress = [&](const std::string& stage, int done, int total) {
    if (o.progress) o.progress(stage, done, total);
  };
  PoseSceneSettings ss;
  ss.seed = o.seed;
  progress("reference views", 0, 1);
  const auto scene = poseScene(ss);
  const viewgraph::PoseEstimator estimator(scene.references, scene.matcher);
  progress("test views", 0, 1);
  const auto views = poseTestViews(scene, o.viewsPerRadius, o.testRadii, o.seed + 100);
  nlohmann::json pose = poseErrorsJson(estimator, views, progress);
  pose["scene"] = {{"reference_views", scene.references.size()},
                   {"test_views", views.size()},
                   {"grid_step_deg", ss.gridStepDeg},
                   {"min_elevation_deg", ss.minElevationDeg},
                   {"azimuth_pole_limit_deg", kAzimuthPoleLimit},
                   {"pixel_noise_px", scene.noise.pixelStd},
                   {"scale_noise_relative", scene.noise.scaleStdRelative}};
  // How far the radius from the features' scale carries: the same views with noisier scales.
  for (const double noise : o.scaleNoiseSensitivity) {
    progress("scale noise", 0, 1);
    PoseSceneSettings noisy = ss;
    noisy.scaleNoise = noise;
    const auto ns = poseScene(noisy);
    const viewgraph::PoseEstimator ne(ns.references, ns.matcher);
    const auto nv = poseTestViews(ns, o.viewsPerRadius, o.testRadii, o.seed + 100);
    std::vector<PoseVariant> two;
    for (const auto& v : poseVariants())
      if (v.name == "sii" || v.name == "sii_angles_only") two.push_back(v);
    nlohmann::json row = {{"scale_noise_relative", noise}};
    for (const auto& [name, e] : evaluatePose(ne, nv, two)) {
      row[name] = {{"azimuth_deg", e.azimuthDeg},
                   {"elevation_deg", e.elevationDeg},
                   {"radius_mm", e.radiusMm},
                   {"great_circle_deg", e.greatCircleDeg}};
    }
    pose["scale_noise"].push_back(row);
  }
  // Move: seeded starts 40-80 deg from the goal view.
  const int goal = lookThenMoveGoal(scene);
  std::mt19937_64 rng(o.seed + 200);
  std::uniform_real_distribution<double> az(-180.0, 180.0), el(ss.minElevationDeg, 85.0),
      r(ss.radii.front(), ss.radii.back());
  nlohmann::json runs = nlohmann::json::array();
  for (int k = 0; k < o.lookThenMoveStarts; ++k) {
    progress("look then move", k, o.lookThenMoveStarts);
    sim::HemispherePose start;
    do {
      start = {az(rng), el(rng), r(rng)};
    } while (sim::hemisphereAngleDeg(start, scene.referencePoses[std::size_t(goal)]) < 40.0 ||
             sim::hemisphereAngleDeg(start, scene.referencePoses[std::size_t(goal)]) > 80.0);
    const auto res = runLookThenMove(scene, estimator, start, goal, o.seed + 300 + k);
    runs.push_back({{"start", toJson(start)},
                    {"estimate", toJson(res.lookThenMove.estimate)},
                    {"after_move_mm", res.lookThenMove.afterMoveMm},
                    {"after_move_deg", res.lookThenMove.afterMoveDeg},
                    {"start_error_mm", res.direct.afterMoveMm},
                    {"start_error_deg", res.direct.afterMoveDeg},
                    {"look_then_move", toJson(res.lookThenMove)},
                    {"direct", toJson(res.direct)}});
  }
  pose["look_then_move"] = {{"goal", scene.references[std::size_t(goal)].name}, {"runs", runs}};
  return pose;
}

std::vector<std::string> siiBarMisses(const nlohmann::json& pose, const std::string& part,
                                      double azimuthDeg, double elevationDeg, double radiusMm) {
  std::vector<std::string> misses;
  const auto bar = [&](const char* key, double limit) {
    if (!pose.contains("sii") || !pose["sii"].contains(key)) {
      misses.push_back(part + ".sii." + key + " missing");
      return;
    }
    const double v = pose["sii"][key].get<double>();
    if (!(v <= limit)) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s.sii.%s %.3f > %.3f", part.c_str(), key, v, limit);
      misses.emplace_back(buf);
    }
  };
  bar("azimuth_deg", azimuthDeg);
  bar("elevation_deg", elevationDeg);
  bar("radius_mm", radiusMm);
  if (pose.contains("sii") && pose.contains("snn") &&
      !(pose["sii"]["great_circle_deg"].get<double>() <
        pose["snn"]["great_circle_deg"].get<double>()))
    misses.push_back(part + ": SII's direction is no better than SNN's");
  return misses;
}

std::vector<std::string> checkPose(const nlohmann::json& pose) {
  auto misses = siiBarMisses(pose, "pose", 0.82, 0.26, 20.0);
  if (pose.contains("look_then_move"))
    for (const auto& run : pose["look_then_move"]["runs"])
      if (!run["look_then_move"]["converged"].get<bool>())
        misses.push_back("look_then_move: a run from " + run["start"].dump() + " did not converge");
  return misses;
}

}  // namespace visnav::bench
