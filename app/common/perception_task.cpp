#include "perception_task.h"

#include <future>

#include "background_job.h"
#include "visnav/vision/vision_error.h"

namespace visnav::app {

namespace {

/// State shared by the two tasks; lives as long as the engine holds them (engine thread only).
struct PerceptionTaskState {
  engine::Engine& engine;
  PerceptionTaskConfig config;
  std::shared_ptr<PerceptionControl> control;
  vision::PerceptionPipeline pipeline;
  std::uint64_t settingsVersion = 0, referenceVersion = 0;
  bool referenceFromNext = false;
  std::future<std::shared_ptr<const vision::FeatureProducts>> job;
  std::shared_ptr<const vision::FeatureProducts> features;
  std::shared_ptr<const vision::MotionProducts> motion;
  bool active = false;

  PerceptionTaskState(engine::Engine& e, PerceptionTaskConfig c,
                      std::shared_ptr<PerceptionControl> ctl)
      : engine(e),
        config(std::move(c)),
        control(std::move(ctl)),
        pipeline(control->settings(), config.panTiltIntrinsics, config.omniModel,
                 config.panTiltCamera, config.omniCamera),
        settingsVersion(control->settingsVersion()) {}

  ~PerceptionTaskState() { waitForJob(); }

  std::shared_ptr<const vision::FeatureProducts> waitForJob() {
    if (!job.valid()) return nullptr;
    try {
      return job.get();
    } catch (const std::exception& e) {  // its image was checked before it started
      engine.post(
          engine::SafeStop{std::string("perception: feature extraction failed: ") + e.what()});
      return nullptr;
    }
  }

  /// False (and perception switched off for this run) when nobody needs it.
  bool begin(engine::TaskProducts& products) {
    if (!control->needed()) {
      if (active) {
        waitForJob();
        features.reset();
        motion.reset();
        pipeline.resetMotion();  // the next start pairs fresh frames only
        products.erase(kPerceptionProduct);
        active = false;
      }
      return false;
    }
    active = true;
    if (const auto v = control->settingsVersion(); v != settingsVersion) {
      waitForJob();  // the running job keeps the old extractor; its result is stale
      settingsVersion = v;
      pipeline.configure(control->settings());  // validated by PerceptionControl
      features.reset();
      motion.reset();
    }
    if (const auto r = control->referenceRequest(); r.version != referenceVersion) {
      referenceVersion = r.version;
      referenceFromNext = r.fromNextFeatures;
      if (!r.fromNextFeatures) pipeline.setReference(r.reference);
    }
    return true;
  }

  vision::PerceptionInput input(const engine::CycleContext& c) const {
    vision::PerceptionInput in;
    for (const auto& f : c.frames) {
      vision::CameraImage* slot = f.camera == config.panTiltCamera ? &in.panTilt
                                  : f.camera == config.omniCamera  ? &in.omni
                                                                   : nullptr;
      if (!slot || f.frame.image.empty()) continue;
      vision::CameraImage image{
          f.frame.image, hardware::toSeconds(f.frame.stamp), f.frame.sequence, {}, {}, {}};
      // The robot state at the image's own stamp, not the cycle's (camera latency).
      if (c.history) {
        if (const auto odo = c.history->odometryAt(f.frame.stamp)) image.robotYaw = odo->pose.theta;
        if (const auto pt = c.history->panTiltAt(f.frame.stamp)) {
          image.pan = pt->pan;
          image.tilt = pt->tilt;
        }
      }
      *slot = std::move(image);
    }
    in.robotYaw = c.odometry.pose.theta;
    in.pan = c.panTilt.pan;
    in.tilt = c.panTilt.tilt;
    return in;
  }

  /// A refused image: safe stop naming the camera, and a frame that says why.
  void fault(const engine::CycleContext& c, const std::string& camera, const std::string& what) {
    engine.post(engine::SafeStop{"perception: " + what});
    waitForJob();
    features.reset();
    motion.reset();
    c.products.put(kPerceptionProduct,
                   std::make_shared<const vision::PerceptionFrame>(
                       pipeline.failed(hardware::toSeconds(c.now), camera, what)));
  }

  bool checkInputs(const engine::CycleContext& c, const vision::PerceptionInput& in) {
    if (!in.panTilt.image.empty())
      if (auto e = pipeline.checkPanTilt(in.panTilt.image); !e.empty()) {
        fault(c, config.panTiltCamera, e);
        return false;
      }
    if (!in.omni.image.empty())
      if (auto e = pipeline.checkOmni(in.omni.image); !e.empty()) {
        fault(c, config.omniCamera, e);
        return false;
      }
    return true;
  }

  void publish(const engine::CycleContext& c) {
    c.products.put(kPerceptionProduct,
                   std::make_shared<const vision::PerceptionFrame>(
                       pipeline.compose(hardware::toSeconds(c.now), features, motion)));
  }

  void runFeatures(const engine::CycleContext& c) {
    if (!begin(c.products)) return;
    const auto in = input(c);
    if (!checkInputs(c, in)) return;
    if (auto done = waitForJob()) {
      features = std::move(done);
      if (referenceFromNext) {
        referenceFromNext = false;
        pipeline.setReference(std::make_shared<const vision::FeatureSet>(features->features));
      }
      publish(c);
    }
    if (!in.panTilt.image.empty()) job = startBackground(pipeline.featureJob(in.panTilt));
  }

  void runMotion(const engine::CycleContext& c) {
    if (!begin(c.products)) return;
    const auto in = input(c);
    if (!checkInputs(c, in)) return;
    try {
      motion = pipeline.trackMotion(in);
    } catch (const vision::VisionError& e) {
      fault(c, {}, e.what());
      return;
    }
    publish(c);
  }
};

}  // namespace

void addPerceptionTasks(engine::Engine& engine, const PerceptionTaskConfig& config,
                        std::shared_ptr<PerceptionControl> control) {
  auto state = std::make_shared<PerceptionTaskState>(engine, config, std::move(control));
  engine.addTask("perception.features", config.featurePeriod,
                 [state](const engine::CycleContext& c) { state->runFeatures(c); });
  engine.addTask("perception.motion", config.motionPeriod,
                 [state](const engine::CycleContext& c) { state->runMotion(c); });
}

PerceptionTaskConfig perceptionConfigFor(const engine::DeviceSet& devices) {
  PerceptionTaskConfig config;
  bool havePerspective = false, haveOmni = false;
  for (const auto& cam : devices.cameras) {
    if (cam->kind() == hardware::CameraKind::Perspective && !havePerspective) {
      havePerspective = true;
      config.panTiltCamera = cam->name();
      config.panTiltIntrinsics = cam->intrinsics();
    } else if (cam->kind() == hardware::CameraKind::Omnidirectional && !haveOmni) {
      haveOmni = true;
      config.omniCamera = cam->name();
      config.omniModel = cam->omniModel();
    }
  }
  return config;
}

}  // namespace visnav::app
