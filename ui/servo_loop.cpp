#include "servo_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "servo_poster_world.h"
#include "visnav/sim/free_flying_camera.h"
#include "visnav/sim/projected_feature_camera.h"

namespace visnav::ui {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Matrix3d rotationXyzDeg(const Eigen::Vector3d& deg) {
  const Eigen::Vector3d r = deg * kDeg;
  return (Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

Eigen::Isometry3d desiredCamera(const bench::ServoScenario& s) {
  Eigen::Isometry3d sMcd = Eigen::Isometry3d::Identity();
  sMcd.translation() = Eigen::Vector3d(0, 0, -s.desiredDistance);
  return sMcd;
}

/// The scene of the scenario, built exactly as bench::runServoScenario builds it.
sim::FeatureScene featureScene(const bench::ServoScenario& s) {
  Eigen::Isometry3d wMo = Eigen::Isometry3d::Identity();
  wMo.translation() = s.sceneCentre;
  if (s.scene == "cuboid") {
    wMo.translation().z() += 0.5 * s.cuboidSize.z();
    return sim::texturedCuboid(s.cuboidSize, s.features, s.sceneSeed, wMo);
  }
  return sim::texturedPoster(s.posterWidth, s.posterHeight, s.features, s.sceneSeed, wMo);
}

/// Milliseconds since t0, and t0 moved to now.
double lap(std::chrono::steady_clock::time_point& t0) {
  const auto now = std::chrono::steady_clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - t0).count();
  t0 = now;
  return ms;
}

/// Distance along the optical axis from the camera to the scene plane z = 0 of S (the point the
/// auxiliary views orbit), or `fallback` when the axis does not meet it in front.
double axisDistance(const Eigen::Isometry3d& sMc, double fallback) {
  const Eigen::Vector3d a = sMc.linear().col(2);
  const double z = sMc.translation().z();
  if (a.z() > 0.05 && z < 0) return -z / a.z();
  return fallback;
}

}  // namespace

const char* toString(ServoImageSource s) {
  return s == ServoImageSource::Rendered ? "rendered (sim-osg), SIFT features"
                                         : "projected-feature camera (no rendering)";
}

struct ServoLoop::Observation {
  vision::FeatureSet features;
  std::vector<int> ids;
  std::vector<vision::FeatureMatch> matches;
  cv::Mat image;
};

ServoLoop::ServoLoop(RendererFactory factory, std::filesystem::path textureDir)
    : factory_(std::move(factory)),
      textureDir_(std::move(textureDir)),
      extractor_(vision::FeatureExtractorSettings{vision::ExtractorKind::Sift, 500, {}}) {}

ServoLoop::~ServoLoop() = default;

void ServoLoop::load(const bench::ServoScenario& s) {
  scenario_ = s;
  projected_ =
      std::make_unique<sim::ProjectedFeatureCamera>(s.camera, featureScene(s), s.noise, s.seed);
  source_ = ServoImageSource::ProjectedFeatures;
  renderNote_.clear();
  renderer_.reset();
  if (!factory_) {
    renderNote_ = "no renderer in this session";
  } else {
    try {
      const auto world = servoPosterWorld(s, textureDir_);
      wMs_ = world.wMs;
      renderer_ = factory_(world.world);
      if (renderer_) source_ = ServoImageSource::Rendered;
    } catch (const std::exception& e) {
      renderNote_ = e.what();
    }
  }
  const Eigen::Isometry3d sMcd = desiredCamera(s);
  if (source_ == ServoImageSource::Rendered) {
    sMc_ = sMcd;
    setReference(captureReference());
  } else {
    // the reference is the first image drawn from the camera's noise stream, as in
    // sim::runServoEpisode, so a run here repeats `visnav-cli servo` exactly
    auto view = projected_->view(sMcd);
    reference_ = {};
    reference_.sMc = sMcd;
    reference_.features = std::move(view.features);
    reference_.ids = std::move(view.ids);
  }
  sMc_ = sim::displacedCamera(sMcd, s.startOffset, rotationXyzDeg(s.startRotationDeg));
  configure(s);
}

void ServoLoop::configure(const bench::ServoScenario& f) {
  scenario_.controller = f.controller;
  scenario_.ibvsDepth = f.ibvsDepth;
  scenario_.momentDofs = f.momentDofs;
  scenario_.centroid = f.centroid;
  scenario_.gains = f.gains;
  scenario_.ibvsGain = f.ibvsGain;
  scenario_.limits = f.limits;
  controller_ = bench::makeServoController(scenario_);
  restart();
}

void ServoLoop::restart() {
  if (controller_) controller_->reset();
  summary_ = {};
  tally_ = sim::ConvergenceTally(scenario_.episode);
  lastReason_.clear();
}

void ServoLoop::setPose(const Eigen::Isometry3d& sMc) {
  sMc_ = sMc;
  restart();
}

void ServoLoop::jog(const Eigen::Vector3d& t, const Eigen::Vector3d& r) {
  Eigen::Isometry3d d = Eigen::Isometry3d::Identity();
  d.translation() = t;
  if (r.norm() > 0) d.linear() = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
  setPose(sMc_ * d);
}

void ServoLoop::moveToDisplacedStart() {
  setPose(sim::displacedCamera(reference_.sMc, scenario_.startOffset,
                               rotationXyzDeg(scenario_.startRotationDeg)));
}

cv::Mat ServoLoop::render(const Eigen::Isometry3d& sMc) {
  return renderer_->renderPerspective(wMs_ * sMc, scenario_.camera);
}

ReferenceCapture ServoLoop::captureReference(double spacingDeg, int auxiliary) {
  if (source_ != ServoImageSource::Rendered)
    throw std::runtime_error("capturing a reference view needs the rendered camera (" +
                             renderNote_ + ")");
  ReferenceCapture c;
  c.sMc = sMc_;
  c.camera = scenario_.camera;
  const double d = axisDistance(sMc_, scenario_.desiredDistance);
  std::vector<Eigen::Vector2d> orbits{{0, 0}};
  const std::vector<Eigen::Vector2d> ring{{1, 0}, {-1, 0},  {0, 1},  {0, -1},
                                          {1, 1}, {-1, -1}, {1, -1}, {-1, 1}};
  for (int i = 0; i < auxiliary; ++i)
    orbits.push_back(ring[std::size_t(i) % ring.size()] * spacingDeg * (1 + i / 8));
  for (const auto& o : orbits) {
    // orbit about the point on the optical axis at the poster: c*M_aux = T(d) R T(-d)
    Eigen::Isometry3d pivot = Eigen::Isometry3d::Identity(), back = pivot, rot = pivot;
    pivot.translation() = Eigen::Vector3d(0, 0, d);
    back.translation() = Eigen::Vector3d(0, 0, -d);
    rot.linear() = (Eigen::AngleAxisd(o.x() * kDeg, Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(o.y() * kDeg, Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
    cv::Mat image = render(sMc_ * pivot * rot * back);
    c.features.push_back(extractor_.extract(image));
    c.images.push_back(std::move(image));
    c.orbitDeg.push_back(o);
  }
  const std::vector<vision::FeatureSet> aux(c.features.begin() + 1, c.features.end());
  c.counts = selection_.selectOffline(c.features.front(), aux).counts;
  return c;
}

void ServoLoop::setReference(const ReferenceCapture& views) {
  if (views.features.empty()) throw std::invalid_argument("a reference needs at least one view");
  const std::vector<vision::FeatureSet> aux(views.features.begin() + 1, views.features.end());
  reference_ = {};
  reference_.sMc = views.sMc;
  if (!views.images.empty()) reference_.image = views.images.front();
  reference_.selected = selection_.selectOffline(views.features.front(), aux);
  reference_.features = reference_.selected.features;
  scenario_.desiredDistance = axisDistance(views.sMc, scenario_.desiredDistance);
  if (controller_) configure(scenario_);  // IBVS's desired depth follows the reference
}

ServoLoop::Observation ServoLoop::observe(bool forControl, ServoFrame& f) {
  Observation o;
  auto t0 = std::chrono::steady_clock::now();
  if (source_ == ServoImageSource::Rendered) {
    o.image = render(sMc_);
    f.msImage = lap(t0);
    o.features = extractor_.extract(o.image);
    f.msFeatures = lap(t0);
    o.matches = selection_.selectOnline(o.features, reference_.selected).matches;
    f.msMatching = lap(t0);
    return o;
  }
  // previews never draw from the noise stream, so jogging does not change a later run
  auto view = forControl ? projected_->view(sMc_) : projected_->exactView(sMc_);
  f.msImage = lap(t0);
  sim::ProjectedView ref{reference_.features, reference_.ids};
  o.matches = sim::matchByIdentity(view, ref);
  f.msMatching = lap(t0);
  o.features = std::move(view.features);
  o.ids = std::move(view.ids);
  return o;
}

ServoFrame ServoLoop::preview() {
  ServoFrame f;
  f.preview = true;
  auto o = observe(false, f);
  f.current = std::move(o.features);
  f.matches = std::move(o.matches);
  f.image = std::move(o.image);
  f.sMc = sMc_;
  f.record.task = sim::taskSpaceError(reference_.sMc, sMc_);
  f.record.matches = int(f.matches.size());
  return f;
}

ServoFrame ServoLoop::step() {
  if (summary_.finished) throw std::logic_error("the servo run has finished; restart it first");
  const auto& st = scenario_.episode;
  ServoFrame f;
  auto o = observe(true, f);
  auto t0 = std::chrono::steady_clock::now();
  const servo::ServoOutput out = controller_->compute(o.features, reference_.features, o.matches);
  f.msLaw = lap(t0);
  auto& rec = f.record;
  const int i = summary_.iterationsRun;
  rec.iteration = i;
  rec.task = sim::taskSpaceError(reference_.sMc, sMc_);  // oracle
  rec.featureErrors = out.featureErrors;
  rec.matches = out.matches;
  rec.twist = out.twist;
  rec.state = out.state;
  rec.reason = out.reason;
  rec.distance = (sMc_.translation() - scenario_.sceneCentre).norm();
  if (!out.reason.empty()) lastReason_ = out.reason;
  tally_.record(i, rec.task, out.state);
  summary_.converged = tally_.converged();
  summary_.iterations = tally_.iterations();
  summary_.controllerConverged = tally_.controllerConverged();
  summary_.controllerIterations = tally_.controllerIterations();
  summary_.iterationsRun = i + 1;
  f.current = std::move(o.features);
  f.matches = std::move(o.matches);
  f.image = std::move(o.image);
  f.sMc = sMc_;
  sim::FreeFlyingCamera body(sMc_);
  body.apply(out.twist.v, out.twist.w, st.dt);
  sMc_ = body.pose();
  summary_.finished = summary_.iterationsRun >= st.maxIterations || tally_.stopRequested();
  finishSummary();
  return f;
}

void ServoLoop::finishSummary() {
  summary_.residualMm = tally_.residualMm();
  summary_.residualDeg = tally_.residualDeg();
  summary_.failure.clear();
  if (summary_.finished && !summary_.converged)
    summary_.failure = tally_.failure(summary_.iterationsRun, lastReason_);
}

std::vector<std::string> ServoLoop::errorNames() const {
  return controller_ ? controller_->errorNames() : std::vector<std::string>{};
}

std::string ServoLoop::controllerName() const {
  return controller_ ? controller_->name() : std::string{};
}

}  // namespace visnav::ui
