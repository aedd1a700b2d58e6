#include "visnav/vision/perception_pipeline.h"

#include <Eigen/Geometry>
#include <chrono>

#include "visnav/vision/image_check.h"
#include "visnav/vision/omni_perspective_view.h"
#include "visnav/vision/orientation_change.h"
#include "visnav/vision/vision_error.h"

namespace visnav::vision {

namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::string field(const char* name, const std::string& what) {
  return std::string("perception setting '") + name + "': " + what;
}

/// Flow on the 200x90 omni views: smaller window and corner budget than on 640x480 (the
/// settings of bench/perception_bench_scenes.cpp), per-cell quotas on the frontal view.
OpticalFlowSettings omniFlowSettings(const PerceptionSettings& s, bool frontal) {
  OpticalFlowSettings f;
  f.maxCorners = 150;
  f.windowSize = 15;
  f.baselineFrames = s.flowBaselineFrames;
  if (frontal) {
    f.cornerCols = s.ttcCols;
    f.cornerRows = s.ttcRows;
    f.cornersPerCell = 8;
  }
  return f;
}

}  // namespace

std::string PerceptionSettings::validate() const {
  if (maxFeatures < 0 || maxFeatures > 20000)
    return field("maxFeatures", "must be in 0..20000, is " + std::to_string(maxFeatures));
  if (!(matcher.ratio > 0.0 && matcher.ratio <= 1.0))
    return field("ratio", "must be in (0, 1], is " + std::to_string(matcher.ratio));
  if (ttcCols < 1 || ttcCols > 40)
    return field("ttcCols", "must be in 1..40, is " + std::to_string(ttcCols));
  if (ttcRows < 1 || ttcRows > 20)
    return field("ttcRows", "must be in 1..20, is " + std::to_string(ttcRows));
  if (flowBaselineFrames < 1 || flowBaselineFrames > 30)
    return field("flowBaselineFrames",
                 "must be in 1..30, is " + std::to_string(flowBaselineFrames));
  return {};
}

/// The heavy stage's state, shared with jobs running on other threads (never changed).
struct PerceptionPipeline::FeatureStage {
  FeatureExtractor extractor;
  Matcher matcher;
  PerceptionProducts products;
  std::string who;
  cv::Size size;
};

struct PerceptionPipeline::Impl {
  OmniPerspectiveViews views;
  FlowBaseline frontal, left, right, panTilt;
  TimeToContactGrid grid;
  std::shared_ptr<const MotionProducts> last;
  double lastOmniTime = -1e300, lastPanTiltTime = -1e300;

  Impl(const PerceptionSettings& s, const geometry::ParabolicOmniModel& omni)
      : views(omni),
        frontal(omniFlowSettings(s, true)),
        left(omniFlowSettings(s, false)),
        right(omniFlowSettings(s, false)),
        panTilt([&] {
          OpticalFlowSettings f;
          f.baselineFrames = s.flowBaselineFrames;
          return f;
        }()),
        grid([&] {
          TimeToContactGridSettings g;
          g.cols = s.ttcCols;
          g.rows = s.ttcRows;
          return g;
        }()) {}
};

PerceptionPipeline::PerceptionPipeline(PerceptionSettings settings,
                                       geometry::CameraIntrinsics panTilt,
                                       geometry::ParabolicOmniModel omni, std::string panTiltName,
                                       std::string omniName)
    : panTiltK_(panTilt),
      omniModel_(omni),
      panTiltName_(std::move(panTiltName)),
      omniName_(std::move(omniName)) {
  configure(settings);
}

PerceptionPipeline::~PerceptionPipeline() = default;

void PerceptionPipeline::configure(const PerceptionSettings& s) {
  if (const auto e = s.validate(); !e.empty()) throw VisionError(e);
  const bool flowChanged = !impl_ || s.ttcCols != settings_.ttcCols ||
                           s.ttcRows != settings_.ttcRows ||
                           s.flowBaselineFrames != settings_.flowBaselineFrames;
  FeatureExtractorSettings fe;
  fe.kind = s.extractor;
  fe.maxFeatures = s.maxFeatures;
  fe.expectedSize = {panTiltK_.width, panTiltK_.height};
  featureStage_ = std::make_shared<const FeatureStage>(
      FeatureStage{FeatureExtractor(fe), Matcher(s.matcher), s.products,
                   "camera '" + panTiltName_ + "'", fe.expectedSize});
  if (flowChanged) impl_ = std::make_unique<Impl>(s, omniModel_);
  settings_ = s;
}

void PerceptionPipeline::setReference(std::shared_ptr<const FeatureSet> reference) {
  reference_ = std::move(reference);
}

std::string PerceptionPipeline::checkPanTilt(const cv::Mat& image) const {
  try {
    requireImage(("camera '" + panTiltName_ + "'").c_str(), image,
                 {panTiltK_.width, panTiltK_.height});
  } catch (const ImageError& e) {
    return e.what();
  }
  return {};
}

std::string PerceptionPipeline::checkOmni(const cv::Mat& image) const {
  try {
    requireImage(("camera '" + omniName_ + "'").c_str(), image, {omniModel_.size, omniModel_.size});
  } catch (const ImageError& e) {
    return e.what();
  }
  return {};
}

PerceptionPipeline::FeatureJob PerceptionPipeline::featureJob(CameraImage panTilt) const {
  return [stage = featureStage_, reference = reference_,
          in = std::move(panTilt)]() -> std::shared_ptr<const FeatureProducts> {
    if (!stage->products.features || in.image.empty()) return nullptr;
    requireImage(stage->who.c_str(), in.image, stage->size);
    auto out = std::make_shared<FeatureProducts>();
    out->time = in.time;
    out->robotYaw = in.robotYaw;
    out->pan = in.pan;
    out->tilt = in.tilt;
    out->sequence = in.sequence;
    out->imageSize = in.image.size();
    auto t0 = std::chrono::steady_clock::now();
    out->features = stage->extractor.extract(in.image);
    out->extractMs = msSince(t0);
    if (stage->products.matches && reference && reference->kind == out->features.kind) {
      t0 = std::chrono::steady_clock::now();
      out->reference = reference;
      out->matches = stage->matcher.match(out->features, *reference);  // empty sets: no matches
      out->rotationDeg =
          circularMedianDegrees(orientationChanges(out->features, *reference, out->matches));
      out->matchMs = msSince(t0);
    }
    return out;
  };
}

std::shared_ptr<const FeatureProducts> PerceptionPipeline::extractFeatures(
    const CameraImage& panTilt) const {
  return featureJob(panTilt)();
}

Eigen::Matrix3d PerceptionPipeline::panTiltOrientation(double robotYaw, double pan, double tilt) {
  // W and the omni frame O: y up, z ahead, x left; a camera looking along z has OpenCV axes
  // diag(-1, -1, 1) in it. Pan turns about up (+ = left), tilt about the camera's x (+ = up).
  const Eigen::Matrix3d cvInO = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  return Eigen::AngleAxisd(robotYaw + pan, Eigen::Vector3d::UnitY()).toRotationMatrix() * cvInO *
         Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

Eigen::Matrix3d PerceptionPipeline::omniViewOrientation(double robotYaw,
                                                        const Eigen::Matrix3d& oRv) {
  return Eigen::AngleAxisd(robotYaw, Eigen::Vector3d::UnitY()).toRotationMatrix() * oRv;
}

std::shared_ptr<const MotionProducts> PerceptionPipeline::trackMotion(const PerceptionInput& in) {
  auto& m = *impl_;
  const bool omniNew =
      settings_.products.omniMotion && !in.omni.image.empty() && in.omni.time > m.lastOmniTime;
  const bool panTiltNew = settings_.products.panTiltFlow && !in.panTilt.image.empty() &&
                          in.panTilt.time > m.lastPanTiltTime;
  if (!omniNew && !panTiltNew) return m.last;  // nothing new since the last run
  auto out = std::make_shared<MotionProducts>();
  if (m.last) *out = *m.last;  // keep the part that has no new image
  out->time = std::max(omniNew ? in.omni.time : 0.0, panTiltNew ? in.panTilt.time : 0.0);
  if (omniNew) {
    requireImage(("camera '" + omniName_ + "'").c_str(), in.omni.image,
                 {omniModel_.size, omniModel_.size});
    m.lastOmniTime = in.omni.time;
    const double omniYaw = in.omni.robotYaw.value_or(in.robotYaw);  // at the image's time
    auto t0 = std::chrono::steady_clock::now();
    const auto images = m.views.reconstruct(in.omni.image);
    out->frontal = images.frontal;
    out->left = images.left;
    out->right = images.right;
    out->frontalK = m.views.frontal().intrinsics();
    out->leftK = m.views.left().intrinsics();
    out->rightK = m.views.right().intrinsics();
    out->viewsMs = msSince(t0);
    t0 = std::chrono::steady_clock::now();
    const double t = in.omni.time;
    // eq. A.3-A.4: each view's flow purged with the robot's yaw change from odometry.
    out->frontalFlow = m.frontal.push(
        out->frontal, t, omniViewOrientation(omniYaw, m.views.frontal().oRv()), out->frontalK);
    out->leftFlow =
        m.left.push(out->left, t, omniViewOrientation(omniYaw, m.views.left().oRv()), out->leftK);
    out->rightFlow = m.right.push(out->right, t,
                                  omniViewOrientation(omniYaw, m.views.right().oRv()), out->rightK);
    out->flowMs = msSince(t0);
    t0 = std::chrono::steady_clock::now();
    out->ttc = m.grid.compute(out->frontalFlow, out->frontalK);  // eq. 3.2, 3.3, 3.5, 3.6
    out->leftTtc = peripheralTimeToContact(out->leftFlow, out->leftK, m.views.left().oRv());
    out->rightTtc = peripheralTimeToContact(out->rightFlow, out->rightK, m.views.right().oRv());
    out->ttcMs = msSince(t0);
    out->omni = true;
  }
  if (panTiltNew) {
    requireImage(("camera '" + panTiltName_ + "'").c_str(), in.panTilt.image,
                 {panTiltK_.width, panTiltK_.height});
    m.lastPanTiltTime = in.panTilt.time;
    const auto t0 = std::chrono::steady_clock::now();
    out->panTiltFlow = m.panTilt.push(
        in.panTilt.image, in.panTilt.time,
        panTiltOrientation(in.panTilt.robotYaw.value_or(in.robotYaw),
                           in.panTilt.pan.value_or(in.pan), in.panTilt.tilt.value_or(in.tilt)),
        panTiltK_);
    out->panTiltFlowMs = msSince(t0);
    out->panTilt = true;
  }
  m.last = out;
  return out;
}

PerceptionFrame PerceptionPipeline::compose(double time,
                                            std::shared_ptr<const FeatureProducts> features,
                                            std::shared_ptr<const MotionProducts> motion) {
  PerceptionFrame f;
  f.number = ++frames_;
  f.time = time;
  f.features = std::move(features);
  f.motion = std::move(motion);
  return f;
}

void PerceptionPipeline::resetMotion() {
  impl_ = std::make_unique<Impl>(settings_, omniModel_);
}

PerceptionFrame PerceptionPipeline::failed(double time, std::string camera, std::string error) {
  resetMotion();  // the flow must not pair an image from before the fault with one after it
  PerceptionFrame f;
  f.number = ++frames_;
  f.time = time;
  f.errorCamera = std::move(camera);
  f.error = std::move(error);
  return f;
}

PerceptionFrame PerceptionPipeline::process(const PerceptionInput& in, bool runFeatures,
                                            std::shared_ptr<const FeatureProducts> previous) {
  const double time = std::max(in.omni.time, in.panTilt.time);
  if (!in.panTilt.image.empty())
    if (auto e = checkPanTilt(in.panTilt.image); !e.empty()) return failed(time, panTiltName_, e);
  if (!in.omni.image.empty())
    if (auto e = checkOmni(in.omni.image); !e.empty()) return failed(time, omniName_, e);
  auto features = runFeatures ? extractFeatures(in.panTilt) : std::move(previous);
  auto motion = trackMotion(in);
  return compose(time, std::move(features), std::move(motion));
}

}  // namespace visnav::vision
