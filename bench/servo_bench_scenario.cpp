#include "servo_bench_scenario.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "visnav/servo/generic_moments.h"
#include "visnav/servo/ibvs_controller.h"
#include "visnav/servo/virtual_plane_controller.h"
#include "visnav/sim/arm_models.h"

namespace visnav::bench {

namespace {

using Json = nlohmann::json;
constexpr double kDeg = std::numbers::pi / 180.0;

/// One JSON object of the scenario file: typed reads by key, each failure naming file and field
/// path, finish() refusing keys never read.
class Fields {
 public:
  Fields(const Json& j, std::string path, const std::filesystem::path& file)
      : j_(j), path_(std::move(path)), file_(file) {
    if (!j_.is_object()) fail(path_, "expected an object");
  }
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw std::runtime_error(file_.string() + ": field '" + (field.empty() ? "(top)" : field) +
                             "': " + what);
  }
  std::string at(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }
  const Json* get(const std::string& k) {
    known_.insert(k);
    const auto it = j_.find(k);
    return it == j_.end() ? nullptr : &*it;
  }
  double number(const std::string& k, double fallback, double lo = -1e300, double hi = 1e300) {
    const Json* v = get(k);
    if (!v) return fallback;
    if (!v->is_number()) fail(at(k), "expected a number");
    const double x = v->get<double>();
    if (!std::isfinite(x) || x < lo || x > hi) {
      std::ostringstream s;
      s << "expected a number in [" << lo << ", " << hi << "], got " << x;
      fail(at(k), s.str());
    }
    return x;
  }
  int integer(const std::string& k, int fallback, int lo, int hi) {
    const Json* v = get(k);
    if (!v) return fallback;
    if (!v->is_number_integer()) fail(at(k), "expected an integer");
    const auto x = v->get<std::int64_t>();
    if (x < lo || x > hi)
      fail(at(k), "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                      "], got " + std::to_string(x));
    return int(x);
  }
  bool boolean(const std::string& k, bool fallback) {
    const Json* v = get(k);
    if (!v) return fallback;
    if (!v->is_boolean()) fail(at(k), "expected true or false");
    return v->get<bool>();
  }
  std::string choice(const std::string& k, const std::string& fallback,
                     const std::vector<std::string>& allowed) {
    const Json* v = get(k);
    if (!v) return fallback;
    if (!v->is_string()) fail(at(k), "expected a string");
    const auto s = v->get<std::string>();
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), s) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(at(k), "expected one of " + list + ", got '" + s + "'");
    }
    return s;
  }
  template <int N>
  Eigen::Matrix<double, N, 1> vec(const std::string& k, const Eigen::Matrix<double, N, 1>& fb,
                                  bool required = false) {
    const Json* v = get(k);
    if (!v) {
      if (required) fail(at(k), "required");
      return fb;
    }
    if (!v->is_array() || v->size() != std::size_t(N))
      fail(at(k), "expected an array of " + std::to_string(N) + " numbers");
    Eigen::Matrix<double, N, 1> out;
    for (int i = 0; i < N; ++i) {
      if (!(*v)[std::size_t(i)].is_number() || !std::isfinite((*v)[std::size_t(i)].get<double>()))
        fail(at(k) + "[" + std::to_string(i) + "]", "expected a finite number");
      out(i) = (*v)[std::size_t(i)].get<double>();
    }
    return out;
  }
  std::optional<Fields> object(const std::string& k) {
    const Json* v = get(k);
    if (!v) return std::nullopt;
    return Fields(*v, at(k), file_);
  }
  void finish() const {
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (!known_.count(it.key())) {
        std::string list;
        for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
        fail(at(it.key()), "unknown field (known here: " + list + ")");
      }
  }

 private:
  const Json& j_;
  std::string path_;
  const std::filesystem::path& file_;
  std::set<std::string> known_;
};

servo::DofArray toDof(const Eigen::Matrix<double, 6, 1>& v) {
  return {v(0), v(1), v(2), v(3), v(4), v(5)};
}
Eigen::Matrix<double, 6, 1> fromDof(const servo::DofArray& a) {
  return Eigen::Matrix<double, 6, 1>(a.data());
}

/// IBVS with the six generic moment errors in its trace (observed only, not in its law).
class ObservedIbvs final : public servo::VisualServoController {
 public:
  ObservedIbvs(const geometry::CameraIntrinsics& k, servo::IbvsSettings s) : k_(k), ibvs_(k, s) {
    moments_.focal = 0.5 * (k.fx + k.fy);
  }
  servo::ServoOutput compute(const vision::FeatureSet& c, const vision::FeatureSet& r,
                             const std::vector<vision::FeatureMatch>& m) override {
    auto out = ibvs_.compute(c, r, m);
    const auto e = servo::momentErrors(servo::matchedPairs(c, r, m, k_), moments_);
    out.featureErrors.assign(e.e.begin(), e.e.end());
    return out;
  }
  void reset() override { ibvs_.reset(); }
  std::string name() const override { return ibvs_.name(); }
  std::vector<std::string> errorNames() const override {
    return {"e_x", "e_y", "e_z", "e_alpha", "e_beta", "e_gamma"};
  }

 private:
  geometry::CameraIntrinsics k_;
  servo::IbvsController ibvs_;
  servo::GenericMomentsSettings moments_;
};

}  // namespace

ServoScenario defaultServoScenario() {
  ServoScenario s;
  s.camera = geometry::CameraIntrinsics::centred(640, 480, 600.0);
  s.episode.maxIterations = 1000;
  return s;
}

ServoScenario loadServoScenario(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  Json j;
  try {
    j = Json::parse(text.str(), nullptr, true, true);
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": not valid JSON: " + e.what());
  }
  ServoScenario s = defaultServoScenario();
  Fields top(j, "", file);
  s.name = top.choice("name", file.stem().string(), {});
  s.description = top.choice("description", "", {});
  s.desiredDistance = top.number("desired_distance", 0.5, 0.05, 10.0);
  if (auto st = top.object("start")) {
    s.startOffset = st->vec<3>("offset", s.startOffset);
    s.startRotationDeg = st->vec<3>("rotation_deg", s.startRotationDeg);
    st->finish();
  } else {
    top.fail("start", "required (offset and rotation_deg of the start camera)");
  }
  if (auto sc = top.object("scene")) {
    s.scene = sc->choice("type", "poster", {"poster", "cuboid"});
    s.posterWidth = sc->number("width", 0.6, 0.01, 10.0);
    s.posterHeight = sc->number("height", 0.4, 0.01, 10.0);
    s.cuboidSize = sc->vec<3>("size", s.cuboidSize);
    if (s.cuboidSize.minCoeff() <= 0) sc->fail(sc->at("size"), "extents must be positive");
    s.features = sc->integer("features", s.scene == "poster" ? 300 : 60, 4, 100000);
    s.sceneCentre = sc->vec<3>("centre", s.sceneCentre);
    s.sceneSeed = std::uint64_t(sc->integer("seed", 7, 0, 2147483647));
    sc->finish();
  }
  if (const Json* cv = top.get("camera"); cv && cv->is_string()) {
    s.mount = top.choice("camera", "free", {"free", "arm6", "katana5"});
  } else if (auto c = top.object("camera")) {
    s.mount = c->choice("mount", "free", {"free", "arm6", "katana5"});
    s.camera.width = c->integer("width", 640, 16, 16384);
    s.camera.height = c->integer("height", 480, 16, 16384);
    s.camera.fx = c->number("fx", 600.0, 1.0, 1e5);
    s.camera.fy = c->number("fy", s.camera.fx, 1.0, 1e5);
    s.camera.cx = c->number("cx", 0.5 * (s.camera.width - 1), 0.0, s.camera.width);
    s.camera.cy = c->number("cy", 0.5 * (s.camera.height - 1), 0.0, s.camera.height);
    c->finish();
  }
  if (auto n = top.object("noise")) {
    s.noise.pixelStd = n->number("pixel_std", s.noise.pixelStd, 0.0, 100.0);
    s.noise.orientationStdDeg = n->number("orientation_std_deg", s.noise.orientationStdDeg, 0, 180);
    s.noise.scaleStdRelative = n->number("scale_std_relative", s.noise.scaleStdRelative, 0, 1);
    n->finish();
  }
  if (auto a = top.object("arm")) {
    const bool ms = a->get("latency_ms") != nullptr, it = a->get("latency_iterations") != nullptr;
    if (ms && it) a->fail(a->at("latency_ms"), "give latency_ms or latency_iterations, not both");
    s.arm.latency = a->number("latency_ms", 0.0, 0.0, 10000.0) * 1e-3;
    if (it) s.arm.latency = a->integer("latency_iterations", 0, 0, 1000) * s.episode.dt;
    s.arm.lambdaMax = a->number("damping", s.arm.lambdaMax, 0.0, 10.0);
    s.arm.singularThreshold = a->number("singular_threshold", s.arm.singularThreshold, 0.0, 10.0);
    a->finish();
  }
  s.seed = std::uint64_t(top.integer("seed", 1, 0, 2147483647));
  // default tuning starts: the scenario's start mirrored in x, y and the rotations
  for (const Eigen::Vector3d sign : {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(-1, 1, -1),
                                     Eigen::Vector3d(1, -1, -1), Eigen::Vector3d(-1, -1, 1)}) {
    ServoStart st;
    st.offset = Eigen::Vector3d(sign.x() * s.startOffset.x(), sign.y() * s.startOffset.y(),
                                s.startOffset.z());
    st.rotationDeg = s.startRotationDeg * sign.z();
    s.tuning.starts.push_back(st);
  }
  if (auto t = top.object("tuning")) {
    auto& tu = s.tuning;
    if (const Json* arr = t->get("starts")) {
      if (!arr->is_array() || arr->empty())
        t->fail(t->at("starts"), "expected a non-empty array of {offset, rotation_deg}");
      tu.starts.clear();
      for (std::size_t i = 0; i < arr->size(); ++i) {
        Fields f((*arr)[i], t->at("starts") + "[" + std::to_string(i) + "]", file);
        ServoStart st;
        st.offset = f.vec<3>("offset", st.offset);
        st.rotationDeg = f.vec<3>("rotation_deg", st.rotationDeg);
        f.finish();
        tu.starts.push_back(st);
      }
    }
    tu.heldOut = t->integer("held_out", tu.heldOut, 0, 10000);
    tu.heldOutSeed = std::uint64_t(t->integer("held_out_seed", 2, 0, 2147483647));
    tu.heldOutOffset = t->vec<3>("held_out_offset", tu.heldOutOffset);
    tu.heldOutRotationDeg = t->vec<3>("held_out_rotation_deg", tu.heldOutRotationDeg);
    tu.horizon = t->number("horizon_s", tu.horizon, 0.04, 3600.0);
    tu.piecewiseLinear =
        t->choice("quadrature", tu.piecewiseLinear ? "piecewise_linear" : "left_rectangle",
                  {"piecewise_linear", "left_rectangle"}) == "piecewise_linear";
    tu.convergencePenalty = t->number("convergence_penalty", tu.convergencePenalty, 0.0, 100.0);
    tu.tuneKd = t->choice("parameters", tu.tuneKd ? "kp+kd" : "kp", {"kp", "kp+kd"}) == "kp+kd";
    const auto range = t->vec<2>("derivative_time_range",
                                 Eigen::Vector2d(tu.minDerivativeTime, tu.maxDerivativeTime));
    if (!(range(0) >= -1.0 && range(0) <= range(1) && range(1) <= 1000.0))
      t->fail(t->at("derivative_time_range"), "expected [min, max] with -1 <= min <= max <= 1000");
    tu.minDerivativeTime = range(0);
    tu.maxDerivativeTime = range(1);
    t->finish();
  }
  s.controller = top.choice("controller", "moments", {"moments", "ibvs", "virtual-plane"});
  if (auto m = top.object("moments")) {
    s.momentDofs = m->integer("dofs", 6, 4, 6);
    if (s.momentDofs == 5) m->fail(m->at("dofs"), "expected 4 or 6");
    s.centroid = m->choice("centroid", "decoupled", {"decoupled", "conventional"});
    s.depthMoment = m->choice("depth", "mean_scale", {"mean_scale", "mean_distance"});
    m->finish();
  }
  if (auto i = top.object("ibvs")) {
    s.ibvsDepth = i->choice("depth", "current", {"desired", "current", "mean"});
    i->finish();
  }
  if (auto g = top.object("gains")) {
    s.gains.kp = toDof(g->vec<6>("kp", fromDof(s.gains.kp)));
    s.gains.kd = toDof(g->vec<6>("kd", fromDof(s.gains.kd)));
    s.ibvsGain = g->number("ibvs", s.ibvsGain, 0.0, 100.0);
    g->finish();
  }
  if (auto l = top.object("saturation")) {
    s.limits.linear = l->number("linear", s.limits.linear, 1e-6, 100.0);
    s.limits.angular = l->number("angular_deg", s.limits.angular / kDeg, 1e-6, 3600.0) * kDeg;
    l->finish();
  }
  s.episode.maxIterations = top.integer("max_iterations", s.episode.maxIterations, 1, 1000000);
  if (auto st = top.object("stopping")) {
    auto& e = s.episode;
    e.stopAfterConverged = st->integer("stop_after_converged", e.stopAfterConverged, 0, 1000000);
    e.hold = st->integer("hold", e.hold, 1, 100000);
    e.convergedMm = st->number("converged_mm", e.convergedMm, 0.0, 1e6);
    e.convergedDeg = st->number("converged_deg", e.convergedDeg, 0.0, 360.0);
    e.residualWindow = st->integer("residual_window", e.residualWindow, 1, 100000);
    st->finish();
  }
  top.finish();
  return s;
}

std::unique_ptr<servo::VisualServoController> makeServoController(const ServoScenario& s) {
  if (s.controller == "moments") {
    servo::MomentsControllerSettings m;
    m.moments.dofs = s.momentDofs == 4 ? servo::MomentDofs::Four : servo::MomentDofs::Six;
    if (s.centroid == "conventional") m.moments.centroid = servo::CentroidWeights::Conventional;
    if (s.depthMoment == "mean_distance") m.moments.depth = servo::DepthMoment::MeanDistance;
    m.gains = s.gains;
    m.limits = s.limits;
    m.dt = s.episode.dt;
    return std::make_unique<servo::MomentsController>(s.camera, m);
  }
  if (s.controller == "ibvs") {
    servo::IbvsSettings i;
    i.depth = s.ibvsDepth == "desired" ? servo::IbvsDepth::Desired
              : s.ibvsDepth == "mean"  ? servo::IbvsDepth::Mean
                                       : servo::IbvsDepth::Current;
    i.desiredDepth = s.desiredDistance;
    i.gain = s.ibvsGain;
    i.limits = s.limits;
    i.dt = s.episode.dt;
    return std::make_unique<ObservedIbvs>(s.camera, i);
  }
  if (s.controller == "virtual-plane") {
    servo::VirtualPlaneSettings v;
    v.gains = s.gains;
    v.limits = s.limits;
    v.dt = s.episode.dt;
    return std::make_unique<servo::VirtualPlaneController>(s.camera, v);
  }
  throw std::runtime_error("unknown controller '" + s.controller +
                           "' (known: moments, ibvs, virtual-plane)");
}

ServoScenarioRun runServoScenario(const ServoScenario& s) {
  return runServoScenario(s, ServoStart{s.startOffset, s.startRotationDeg});
}

ServoScenarioRun runServoScenario(const ServoScenario& s, const ServoStart& from) {
  Eigen::Isometry3d wMcd = Eigen::Isometry3d::Identity();
  wMcd.translation() = Eigen::Vector3d(0, 0, -s.desiredDistance);
  Eigen::Isometry3d wMo = Eigen::Isometry3d::Identity();
  wMo.translation() = s.sceneCentre;
  sim::FeatureScene scene;
  if (s.scene == "cuboid") {
    wMo.translation().z() += 0.5 * s.cuboidSize.z();  // front face in the z = 0 plane
    scene = sim::texturedCuboid(s.cuboidSize, s.features, s.sceneSeed, wMo);
  } else {
    scene = sim::texturedPoster(s.posterWidth, s.posterHeight, s.features, s.sceneSeed, wMo);
  }
  const Eigen::Vector3d r = from.rotationDeg * kDeg;
  const Eigen::Matrix3d rot = (Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()))
                                  .toRotationMatrix();
  const auto start = sim::displacedCamera(wMcd, from.offset, rot);
  sim::ProjectedFeatureCamera cam(s.camera, std::move(scene), s.noise, s.seed);
  auto controller = makeServoController(s);
  ServoScenarioRun run;
  run.scenario = s.name;
  run.controller = controller->name();
  run.errorNames = controller->errorNames();
  run.mount = s.mount;
  std::unique_ptr<sim::CameraCarrier> carrier;
  if (s.mount == "free") {
    carrier = std::make_unique<sim::FreeCameraCarrier>(start);
  } else {
    auto arm = std::make_unique<sim::EyeInHandArm>(sim::mountedArm(s.mount, wMcd, s.arm));
    const auto e = arm->moveTowards(start);
    run.startErrorMm = e.translationNorm() * 1e3;
    run.startErrorDeg = e.angle() / kDeg;
    carrier = std::move(arm);
  }
  const auto t0 = std::chrono::steady_clock::now();
  run.result = sim::runServoEpisode(cam, *controller, wMcd, *carrier, s.episode);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  run.msPerIteration = run.result.iterationsRun > 0 ? ms / run.result.iterationsRun : 0.0;
  run.lawMsPerIteration = run.result.msPerIteration;
  return run;
}

Json servoRunJson(const ServoScenarioRun& run, bool trace) {
  const auto& r = run.result;
  Json j{{"scenario", run.scenario},
         {"controller", run.controller},
         {"converged", r.converged},
         {"iterations", r.iterations},
         {"controller_converged", r.controllerConverged},
         {"controller_iterations", r.controllerIterations},
         {"iterations_run", r.iterationsRun},
         {"residual_mm", r.residualMm},
         {"residual_deg", r.residualDeg},
         {"max_distance_growth", r.maxDistanceGrowth},
         {"initial_matches", r.initialMatches},
         {"ms_per_iteration", run.msPerIteration},
         {"ms_split",
          {{"law", run.lawMsPerIteration},
           {"projection_and_matching", run.msPerIteration - run.lawMsPerIteration}}},
         {"failure", r.failure},
         {"mount", run.mount},
         {"start_pose_error_mm", run.startErrorMm},
         {"start_pose_error_deg", run.startErrorDeg},
         {"non_executable",
          {{"max_linear", r.maxNonExecutableLinear},
           {"max_angular", r.maxNonExecutableAngular},
           {"mean_linear", r.meanNonExecutableLinear},
           {"mean_angular", r.meanNonExecutableAngular},
           {"iterations", r.iterationsWithNonExecutable},
           {"joint_limit_iterations", r.jointLimitIterations},
           {"speed_limit_iterations", r.speedLimitIterations}}}};
  if (!trace) return j;
  j["feature_error_names"] = run.errorNames;
  Json t = Json::array();
  for (const auto& it : r.trace) {
    const auto& a = it.task;
    Json e{{"i", it.iteration},
           {"task",
            {a.translation.x() * 1e3, a.translation.y() * 1e3, a.translation.z() * 1e3,
             a.rotation.x() / kDeg, a.rotation.y() / kDeg, a.rotation.z() / kDeg}},
           {"features", it.featureErrors},
           {"matches", it.matches},
           {"twist",
            {it.twist.v.x(), it.twist.v.y(), it.twist.v.z(), it.twist.w.x(), it.twist.w.y(),
             it.twist.w.z()}},
           {"state", servo::toString(it.state)},
           {"distance", it.distance}};
    if (!it.reason.empty()) e["reason"] = it.reason;
    if (!it.nonExecutableAxes.empty()) {
      const auto& n = it.nonExecutable;
      e["non_executable"] = {n(0), n(1), n(2), n(3), n(4), n(5)};
      e["non_executable_axes"] = it.nonExecutableAxes;
    }
    if (it.jointLimitHit) e["joint_limit"] = true;
    if (it.speedLimitHit) e["speed_limit"] = true;
    t.push_back(std::move(e));
  }
  j["trace"] = std::move(t);
  return j;
}

}  // namespace visnav::bench
