// The perception pipeline and the engine's perception tasks (issue 4, item 6):
// - driving at 0.4 m/s toward a textured wall in the simulator (lock-step, sim-osg plugin), the
//   "perception" product in telemetry has a ttc grid whose confident cells match the true ttc
//   (SimulatorOracle) and a heading; a textureless wall gives zero confidence (negative control);
// - an image of the wrong size from a camera: the pipeline refuses it naming the camera, the
//   engine stops the actuators and reports the camera (before the fault it drove: control);
// - a textureless image gives zero features and no NaN anywhere downstream;
// - perception runs only while needed, settings apply live, the reference view gets matches.

#include <QtTest>

#include <cmath>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "perception_task.h"
#include "session.h"
#include "visnav/sim/simulation.h"
#include "visnav/vision/vision_error.h"
#include "visnav_build_paths.h"

using namespace visnav;
using namespace std::chrono_literals;
using hardware::Time;

namespace {

const std::string kTextures = visnav::build_paths::sourcePath("/resources/textures");

/// A random texture blurred to the scale LK and SIFT like.
cv::Mat texture(cv::Size size, int seed, bool textured = true) {
  cv::Mat img(size, CV_8UC3, cv::Scalar::all(128));
  if (!textured) return img;
  cv::RNG rng(seed);
  cv::Mat noise(size / 4, CV_8UC1);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 255);
  cv::Mat big;
  cv::resize(noise, big, size, 0, 0, cv::INTER_CUBIC);
  cv::GaussianBlur(big, big, {0, 0}, 1.5);
  cv::cvtColor(big, img, cv::COLOR_GRAY2BGR);
  return img;
}

class RecordingBase final : public hardware::MobileBase {
 public:
  std::string name() const override { return "base"; }
  void setTwist(const geometry::Twist2D& cmd, Time t) override {
    std::lock_guard lock(mutex);
    log.push_back({t, cmd});
  }
  hardware::Odometry readOdometry(Time t) override { return {t, {}, {}, false}; }
  hardware::BaseLimits limits() const override { return {}; }
  std::vector<std::pair<Time, geometry::Twist2D>> entries() {
    std::lock_guard lock(mutex);
    return log;
  }

 private:
  std::mutex mutex;
  std::vector<std::pair<Time, geometry::Twist2D>> log;
};

/// A static camera; from grab number `badFrom` on it returns an image of `badSize`.
class FakeCamera final : public hardware::Camera {
 public:
  FakeCamera(std::string name, hardware::CameraKind kind, cv::Mat image, int badFrom = -1,
             cv::Size badSize = {320, 240})
      : name_(std::move(name)),
        kind_(kind),
        image_(std::move(image)),
        badFrom_(badFrom),
        badSize_(badSize) {}
  std::string name() const override { return name_; }
  hardware::CameraKind kind() const override { return kind_; }
  geometry::CameraIntrinsics intrinsics() const override { return {}; }
  geometry::ParabolicOmniModel omniModel() const override { return {}; }
  hardware::Frame grab(Time t) override {
    ++grabs_;
    cv::Mat img = image_;
    if (badFrom_ >= 0 && grabs_ > badFrom_) cv::resize(image_, img, badSize_);
    return {img, t, std::uint64_t(grabs_)};
  }

 private:
  std::string name_;
  hardware::CameraKind kind_;
  cv::Mat image_;
  int badFrom_, grabs_ = 0;
  cv::Size badSize_;
};

struct FakeRig {
  std::shared_ptr<RecordingBase> base = std::make_shared<RecordingBase>();
  std::shared_ptr<app::PerceptionControl> control;
  std::unique_ptr<engine::Engine> engine;

  FakeRig(double seconds, int omniBadFrom, vision::PerceptionSettings s = {},
          bool textured = true) {
    engine::DeviceSet d;
    d.base = base;
    d.cameras.push_back(std::make_shared<FakeCamera>("pantilt", hardware::CameraKind::Perspective,
                                                     texture({640, 480}, 1, textured)));
    d.cameras.push_back(std::make_shared<FakeCamera>("omni", hardware::CameraKind::Omnidirectional,
                                                     texture({640, 640}, 2, textured),
                                                     omniBadFrom));
    const auto config = app::perceptionConfigFor(d);
    engine::EngineConfig cfg;
    cfg.stopAfter = hardware::fromSeconds(seconds);
    engine = std::make_unique<engine::Engine>(cfg, std::make_shared<hardware::SimulatedClock>(),
                                              std::move(d));
    control = std::make_shared<app::PerceptionControl>(s);
    app::addPerceptionTasks(*engine, config, control);
  }
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

bool finite(const vision::FlowField& f) {
  for (const auto& v : f.vectors)
    if (!std::isfinite(v.from.x) || !std::isfinite(v.to.y)) return false;
  return std::isfinite(f.dt);
}

struct WallRun {
  std::vector<double> trueTtc, measuredTtc, confidence, headingRad;
  int headingChosen = 0;
  int frames = 0, framesWithFeatures = 0;
  bool safeStop = false;
  std::string stopReason;
};

/// Drives at 0.4 m/s toward a wall 3.2 m ahead for `seconds` in the simulator, perception on.
WallRun driveTowardWall(const QString& dir, bool textured, double seconds) {
  const double wallZ = 3.2, speed = 0.4;
  nlohmann::json world = {
      {"format", "visnav-world"},
      {"version", 1},
      {"name", "wall ahead"},
      {"texture_dir", kTextures},
      {"floor", {{"texture", "floor_gravel.jpg"}, {"tile", 1.0}}},
      {"ceiling", {0.93, 0.93, 0.91}},
      {"ceiling_height", 2.6},
      {"ambient", {0.3, 0.3, 0.3}},
      {"lights", {{{"name", "wall light"}, {"position", {0.0, 2.5, 1.0}}, {"intensity", 0.5}}}},
      {"posters",
       {{{"a", {-5.0, wallZ}},
         {"b", {5.0, wallZ}},
         {"bottom", 0.0},
         {"top", 2.6},
         {"material", textured ? nlohmann::json({{"texture", "wall_brick.jpg"}, {"tile", 0.8}})
                               : nlohmann::json({0.7, 0.7, 0.7})}}}},
      {"robot", {{"start", {{"x", 0.0}, {"z", 0.0}, {"heading_deg", 0.0}}}}}};
  const std::string file = (dir + (textured ? "/wall.json" : "/plain.json")).toStdString();
  std::ofstream(file) << world.dump(2);

  app::SimSessionOptions o;
  o.world = file;
  o.engine.stopAfter = hardware::fromSeconds(seconds);
  o.engine.deviceDeadline = std::chrono::seconds(10);  // lock-step: a loaded machine is no fault
  auto session = app::openSimSession(o);
  auto& eng = *session.engine;
  session.perception->require("test", true);
  WallRun r;
  std::uint64_t lastNumber = 0;
  const auto* sim = session.simulation;
  eng.addTask("driver", 0ns, [&](const engine::CycleContext& c) {
    eng.post(engine::TeleopTwist{{speed, 0.0}});
    const auto f = c.products.get<vision::PerceptionFrame>(app::kPerceptionProduct);
    if (!f || f->number == lastNumber) return;
    lastNumber = f->number;
    ++r.frames;
    if (f->features && !f->features->features.empty()) ++r.framesWithFeatures;
    if (!f->motion || !f->motion->omni) return;
    const auto gt = sim->oracle().groundTruth();
    if (gt.twist.v < 0.95 * speed) return;  // still accelerating
    // Flow between t - dt and t: the estimate belongs to the middle of the interval.
    const double dist = wallZ - gt.pose.z + 0.5 * f->motion->frontalFlow.dt * gt.twist.v;
    std::vector<double> cells;
    double conf = 0;
    for (const auto& cell : f->motion->ttc.cells) {
      conf += cell.confidence;
      if (cell.confidence > 0) cells.push_back(cell.ttc);
    }
    r.trueTtc.push_back(dist / gt.twist.v);
    r.measuredTtc.push_back(median(cells));
    r.confidence.push_back(conf / double(f->motion->ttc.cells.size()));
    r.headingRad.push_back(f->motion->ttc.headingRad);
    if (f->motion->ttc.headingColumn >= 0) ++r.headingChosen;
  });
  eng.start();
  eng.waitUntilStopped();
  r.safeStop = eng.telemetry()->safeStop;
  r.stopReason = eng.telemetry()->stopReason;
  return r;
}

}  // namespace

class PerceptionPipelineTests : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;

 private slots:
  void initTestCase() { cv::setNumThreads(2); }

  void wallApproachTtcAgainstGroundTruth() {
    const auto r = driveTowardWall(tmp_.path(), true, 5.5);
    std::vector<double> errors;
    for (std::size_t i = 0; i < r.trueTtc.size(); ++i) {
      qInfo() << "true ttc" << r.trueTtc[i] << "measured" << r.measuredTtc[i] << "confidence"
              << r.confidence[i] << "heading deg" << r.headingRad[i] * 180 / M_PI;
      if (r.trueTtc[i] >= 2.0 && r.trueTtc[i] <= 6.0)
        errors.push_back(std::abs(r.measuredTtc[i] - r.trueTtc[i]) / r.trueTtc[i]);
    }
    QVERIFY2(!r.safeStop, r.stopReason.c_str());
    QVERIFY2(errors.size() >= 15, qPrintable(QString::number(errors.size())));  // 10 Hz
    const double med = median(errors);
    qInfo() << "median relative ttc error (true 2..6 s)" << med << "over" << errors.size();
    QVERIFY2(med <= 0.15, qPrintable(QString::number(med)));
    QVERIFY(median(r.confidence) > 0.02);
    // A wall everywhere ahead: a column is chosen (no turn-around) in nearly every frame.
    QVERIFY(r.headingChosen >= int(0.9 * double(r.headingRad.size())));
    for (double h : r.headingRad) QVERIFY(std::isfinite(h));
    QVERIFY(r.framesWithFeatures >= 5);  // SIFT at 2 Hz on the pan-tilt camera
  }

  void texturelessWallHasNoConfidence() {
    const auto r = driveTowardWall(tmp_.path(), false, 3.0);
    QVERIFY(r.trueTtc.size() >= 15);
    for (std::size_t i = 0; i < r.trueTtc.size(); ++i) {
      QCOMPARE(r.measuredTtc[i], 0.0);  // zero confidence, not a number
      QVERIFY(std::isfinite(r.measuredTtc[i]) && std::isfinite(r.headingRad[i]));
      QVERIFY2(r.confidence[i] < 0.01, qPrintable(QString::number(r.confidence[i])));
    }
  }

  void wrongSizeImageStopsTheActuators() {
    FakeRig rig(3.0, 30);  // the omni camera turns 320x240 at its 31st grab (cycle 30)
    auto& eng = *rig.engine;
    rig.control->require("test", true);
    std::string error, errorCamera;
    int errorCycle = -1;
    eng.addTask("driver", 0ns, [&](const engine::CycleContext& c) {
      eng.post(engine::TeleopTwist{{0.3, 0.0}});
      const auto f = c.products.get<vision::PerceptionFrame>(app::kPerceptionProduct);
      if (f && !f->ok() && errorCycle < 0) {
        errorCycle = int(c.cycle);
        error = f->error;
        errorCamera = f->errorCamera;
      }
    });
    eng.start();
    eng.waitUntilStopped();
    QCOMPARE(QString::fromStdString(errorCamera), QString("omni"));
    QVERIFY2(error.find("camera 'omni'") != std::string::npos &&
                 error.find("320x240") != std::string::npos &&
                 error.find("640x640") != std::string::npos,
             error.c_str());
    QVERIFY(errorCycle >= 30 && errorCycle <= 33);  // the first perception run after it (10 Hz)
    const auto t = eng.telemetry();
    QVERIFY(t->safeStop);
    QVERIFY2(t->stopReason.find("camera 'omni'") != std::string::npos, t->stopReason.c_str());
    const double period = hardware::toSeconds(eng.config().period);
    int movingBefore = 0;
    for (const auto& [time, cmd] : rig.base->entries()) {
      const int cycle = int(std::lround(hardware::toSeconds(time) / period));
      if (cycle < 30 && cmd.v == 0.3) ++movingBefore;
      if (cycle >= errorCycle) QCOMPARE(cmd.v, 0.0);  // from the fault's cycle on
    }
    QCOMPARE(movingBefore, 30);  // negative control: it drove until the bad image
  }

  void wrongImagesAreRefusedNamingTheCamera() {
    vision::PerceptionPipeline p({}, {}, {});
    vision::PerceptionInput in;
    in.panTilt = {texture({640, 480}, 1), 0.1, 1};
    in.omni = {texture({640, 640}, 2), 0.1, 1};
    QVERIFY(p.process(in).ok());  // control
    in.panTilt.image = cv::Mat(480, 640, CV_16UC1, cv::Scalar(0));
    auto f = p.process(in);
    QCOMPARE(QString::fromStdString(f.errorCamera), QString("pantilt"));
    QVERIFY2(f.error.find("camera 'pantilt'") != std::string::npos &&
                 f.error.find("16UC1") != std::string::npos,
             f.error.c_str());
    QVERIFY(!f.features && !f.motion);
    in.panTilt = {texture({640, 480}, 1), 0.2, 2};
    in.omni.image = texture({640, 480}, 2);
    f = p.process(in);
    QCOMPARE(QString::fromStdString(f.errorCamera), QString("omni"));
    QVERIFY2(f.error.find("640x480") != std::string::npos, f.error.c_str());
    // Bad settings name the field.
    vision::PerceptionSettings s;
    s.ttcCols = 0;
    try {
      p.configure(s);
      QFAIL("accepted ttcCols 0");
    } catch (const vision::VisionError& e) {
      QVERIFY2(std::string(e.what()).find("ttcCols") != std::string::npos, e.what());
    }
    QCOMPARE(p.settings().ttcCols, 10);  // the old settings stay
  }

  void zeroFeaturesNeverGiveNaN() {
    for (const bool textured : {false, true}) {
      vision::PerceptionPipeline p({}, {}, {});
      vision::PerceptionInput in;
      in.panTilt.image = texture({640, 480}, 1, textured);
      in.omni.image = texture({640, 640}, 2, textured);
      const auto reference = p.extractFeatures(in.panTilt);
      QVERIFY(reference);
      p.setReference(std::make_shared<const vision::FeatureSet>(reference->features));
      vision::PerceptionFrame f;
      for (int i = 0; i < 4; ++i) {
        in.panTilt.time = in.omni.time = 0.1 * (i + 1);
        in.robotYaw = 0.02 * i;  // a turn, so the purge runs
        f = p.process(in);
        QVERIFY(f.ok());
      }
      QVERIFY(f.features && f.motion);
      const auto& ft = *f.features;
      const auto& m = *f.motion;
      if (!textured) {
        QCOMPARE(int(ft.features.size()), 0);
        QVERIFY(ft.matches.empty());
        QVERIFY(!ft.rotationDeg);  // no matches: no estimate, not NaN
        QVERIFY(m.ttc.turnAround);
        for (const auto& c : m.ttc.cells) {
          QCOMPARE(c.ttc, 0.0);
          QCOMPARE(c.confidence, 0.0);
        }
        QCOMPARE(m.leftTtc.ttc, 0.0);
        QCOMPARE(m.rightTtc.confidence, 0.0);
      } else {
        QVERIFY(ft.features.size() > 100);  // control: texture gives features and matches
        QVERIFY(ft.matches.size() > 100);
        QVERIFY(ft.rotationDeg && std::abs(*ft.rotationDeg) < 0.5);
        QVERIFY(m.frontalFlow.dt > 0 && m.panTiltFlow.rotationPurged);
      }
      for (const auto& c : m.ttc.cells)
        QVERIFY(std::isfinite(c.ttc) && std::isfinite(c.confidence) && std::isfinite(c.divergence));
      for (double v : m.ttc.columnTtc) QVERIFY(std::isfinite(v));
      for (double v : m.ttc.columnConfidence) QVERIFY(std::isfinite(v));
      QVERIFY(std::isfinite(m.ttc.headingRad));
      QVERIFY(std::isfinite(m.leftTtc.ttc) && std::isfinite(m.rightTtc.ttc));
      QVERIFY(finite(m.frontalFlow) && finite(m.panTiltFlow) && finite(m.leftFlow));
    }
  }

  void runsOnlyWhileNeededAndAppliesSettingsLive() {
    FakeRig rig(4.0, -1);
    auto& eng = *rig.engine;
    std::vector<std::pair<int, std::shared_ptr<const vision::PerceptionFrame>>> seen;
    eng.addTask("user", 0ns, [&](const engine::CycleContext& c) {
      if (c.cycle == 15) rig.control->require("gui", true);
      if (c.cycle == 45) {
        auto s = rig.control->settings();
        s.extractor = vision::ExtractorKind::Orb;
        s.maxFeatures = 200;
        s.ttcCols = 6;
        s.ttcRows = 3;
        rig.control->setSettings(s);
        rig.control->useNextFeaturesAsReference();
      }
      if (c.cycle == 100) rig.control->require("gui", false);
      seen.push_back({int(c.cycle), c.products.get<vision::PerceptionFrame>("perception")});
    });
    eng.start();
    eng.waitUntilStopped();
    bool orbSeen = false, matchesSeen = false;
    for (const auto& [cycle, f] : seen) {
      // Switched on in cycle 15 and off in cycle 100: the next 10 Hz run starts / stops it.
      if (cycle < 15 || cycle >= 105) QVERIFY2(!f, qPrintable(QString::number(cycle)));
      if (cycle >= 20 && cycle < 100) QVERIFY2(f && f->ok(), qPrintable(QString::number(cycle)));
      if (!f || !f->features) continue;
      if (f->features->features.kind == vision::ExtractorKind::Orb) {
        orbSeen = true;
        QVERIFY(cycle > 45);
        QVERIFY(f->features->features.size() <= 200);
        if (f->motion) QCOMPARE(f->motion->ttc.cols, 6);
        if (!f->features->matches.empty()) {
          matchesSeen = true;  // the same static image: everything matches, no rotation
          QVERIFY(f->features->matches.size() > 100);
          QVERIFY(std::abs(*f->features->rotationDeg) < 0.5);
        }
      } else {
        QVERIFY(cycle < 62);  // SIFT before the change (+ one feature period of lag)
        QVERIFY(f->features->matches.empty());  // no reference yet
      }
    }
    QVERIFY(orbSeen);
    QVERIFY(matchesSeen);
    QVERIFY(!eng.telemetry()->safeStop);
  }
};

QTEST_MAIN(PerceptionPipelineTests)
#include "test_perception_pipeline.moc"
