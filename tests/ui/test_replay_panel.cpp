// The replay panel (issue 9, docs/recording.md "Replay in the window"): a recorded
// corridor-centering run replayed with two controllers side by side through the application's
// runs (app/gui/replay_runs, bench::openCorridorReplay; a docking run through
// bench::openDockingReplay). Equal gains: the overlaid
// series are identical and equal the recorded controller outputs; changed gains: they differ.
// 2x covers 2 s of recording per wall-clock second (0.5x: half a second); a seek lands on the
// first recorded frame at or after the time; a step lets exactly one engine cycle through.

#include <QElapsedTimer>
#include <QLineSeries>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "reactive_scenario.h"
#include "reactive_scenes.h"
#include "recorded_corridor.h"
#include "recorded_docking.h"
#include "replay_panel.h"
#include "replay_runs.h"
#include "session.h"
#include "visnav/recording/recording.h"
#include "visnav_build_paths.h"

using namespace visnav;
namespace fs = std::filesystem;

namespace {

double maxAbsDifference(const QLineSeries* a, const QLineSeries* b) {
  if (a->count() != b->count()) return 1e9;
  double d = 0;
  for (int i = 0; i < a->count(); ++i) {
    if (a->at(i).x() != b->at(i).x()) return 1e9;
    d = std::max(d, std::abs(a->at(i).y() - b->at(i).y()));
  }
  return d;
}

}  // namespace

class TestReplayPanel : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  fs::path folder_;
  std::unique_ptr<ui::ReplayPanel> panel_;

  void runToEnd() {
    panel_->play();
    QTRY_VERIFY_WITH_TIMEOUT(panel_->runA()->finished() && panel_->runB()->finished(), 60000);
    panel_->refresh();
  }

 private slots:
  void initTestCase() {
    folder_ = fs::path(tmp_.path().toStdString()) / "corridor";
    bench::CorridorRecordOptions o;
    o.folder = folder_;
    o.paths = {visnav::build_paths::sourcePath("/resources/worlds/default.json"),
               visnav::build_paths::sourcePath("/resources/textures"), tmp_.path().toStdString()};
    o.offset = 0.4;
    o.seconds = 3.0;
    bench::recordCorridorRun(o);
    panel_ = std::make_unique<ui::ReplayPanel>();
    panel_->setRunFactory(app::replayRuns());
    panel_->resize(900, 600);
    panel_->show();
  }

  void equalGainsMatchAndReproduceTheRecording() {
    panel_->setSpeed(0);  // lock-step: the recorded cycles exactly
    QVERIFY2(panel_->openRecording(folder_), qPrintable(panel_->lastError()));
    QVERIFY(panel_->isPaused());
    const double ky = panel_->runA()->gain(0), kpsi = panel_->runA()->gain(1);
    panel_->setGainsB(ky, kpsi);
    runToEnd();
    const int n = panel_->seriesA()->count();
    qInfo("equal gains (k_y %.3g, k_psi %.3g): %d steps each", ky, kpsi, n);
    QVERIFY(n >= 20);
    QCOMPARE(maxAbsDifference(panel_->seriesA(), panel_->seriesB()), 0.0);
    // A recomputes what the recorded controller output at every recorded step.
    const auto& recorded = panel_->recording()->telemetry();
    const auto a = panel_->runA()->outputs();
    QCOMPARE(a.size(), recorded.size());
    double d = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      QCOMPARE(a[i].t, recorded[i].t);
      d = std::max(d, std::abs(a[i].twist.omega - recorded[i].twist.omega));
    }
    QVERIFY(d <= 1e-9);
  }

  void changedGainsDiffer() {
    const double ky = panel_->runA()->gain(0), kpsi = panel_->runA()->gain(1);
    panel_->setGainsB(ky * 2.5, kpsi);
    QVERIFY(panel_->isPaused());
    runToEnd();
    const double d = maxAbsDifference(panel_->seriesA(), panel_->seriesB());
    qInfo("k_y %.3g vs %.3g: max |omega_B - omega_A| %.3f rad/s over %d steps", ky, ky * 2.5, d,
          panel_->seriesA()->count());
    QVERIFY(d > 0.02 && d < 1e9);
  }

  void speedScalesRecordedTime_data() {
    QTest::addColumn<double>("speed");
    QTest::newRow("2x") << 2.0;
    QTest::newRow("0.5x (control)") << 0.5;
  }
  void speedScalesRecordedTime() {
    QFETCH(double, speed);
    panel_->setSpeed(speed);
    QVERIFY(panel_->openRecording(folder_));
    const auto t0 = panel_->timeNow();
    QElapsedTimer wall;
    panel_->play();
    wall.start();
    QTest::qWait(1000);
    const double recorded = hardware::toSeconds(panel_->timeNow() - t0);
    const double elapsed = wall.nsecsElapsed() / 1e9;
    panel_->pause();
    qInfo("%.2fx: %.3f s of recording in %.3f s wall (ratio %.3f)", speed, recorded, elapsed,
          recorded / elapsed);
    QVERIFY(std::abs(recorded / elapsed - speed) < 0.05 * speed);
  }

  void seekLandsOnTheFirstFrameAtOrAfter() {
    panel_->setSpeed(1.0);
    QVERIFY(panel_->openRecording(folder_));
    const auto& rec = *panel_->recording();
    const auto& frames = rec.frames(rec.manifest().cameras.at(0).name);
    const double target = 1.234;
    panel_->seekTo(target);
    const auto t = rec.start() + hardware::fromSeconds(target);
    QVERIFY(panel_->seekTime() >= t);
    bool found = false;
    for (std::size_t i = 1; i < frames.size(); ++i)
      if (frames[i].t == panel_->seekTime()) {
        found = true;
        QVERIFY(frames[i - 1].t < t);  // no earlier frame at or after the time
      }
    QVERIFY(found);
    qInfo("seek %.3f s -> %.3f s (frame)", target, hardware::toSeconds(panel_->seekTime()));
    // Paused at the seek: time stands still there; each step lets one cycle through.
    QVERIFY(panel_->isPaused());
    QTest::qWait(300);
    const auto period = rec.manifest().period;
    const auto before = panel_->timeNow();
    QVERIFY(before - panel_->seekTime() <= period);
    panel_->step();
    QTRY_COMPARE(panel_->timeNow(), before + period);
    panel_->step();
    QTRY_COMPARE(panel_->timeNow(), before + 2 * period);
    QTest::qWait(300);
    QCOMPARE(panel_->timeNow(), before + 2 * period);  // and no further
  }

  // What the operator window's Record button makes while someone drives by hand: the devices
  // recorded through the session's RecordingSwitch, a run that names no controller, no
  // telemetry lines. It replays with corridor centering's default gains, said so in the panel;
  // a recording of another controller is refused naming the manifest.
  void aRecordingDrivenByHandReplaysWithDefaultGains() {
    const fs::path work = fs::path(tmp_.path().toStdString());
    auto sc = bench::centeringScenario(
        {visnav::build_paths::sourcePath("/resources/worlds/default.json"),
         visnav::build_paths::sourcePath("/resources/textures"), work.string()},
        0.4, bench::CenteringVariant::Centering, 3.0);
    auto options = bench::reactiveSessionOptions(sc);
    options.recordTo.clear();
    options.engine.stopAfter = std::chrono::seconds(3);
    auto session = app::openSimSession(options);
    QVERIFY(session.recordSwitch);
    const fs::path byHand = work / "by-hand";
    session.recordSwitch->start(byHand, R"({"source": "visnav operator window"})");
    auto& engine = *session.engine;
    engine.addTask("operator", std::chrono::nanoseconds(0), [&engine](const engine::CycleContext&) {
      engine.post(engine::TeleopTwist{{0.3, 0.05}});
    });
    engine.start();
    engine.waitUntilStopped();
    session.recordSwitch->stop();
    const auto rec = recording::Recording::open(byHand);
    QVERIFY(rec->telemetry().empty());
    qInfo("by hand: %zu frames, %.2f s", rec->frameCount(),
          hardware::toSeconds(rec->end() - rec->start()));

    panel_->setSpeed(0);
    QVERIFY2(panel_->openRecording(byHand), qPrintable(panel_->lastError()));
    QVERIFY(!panel_->runA()->recordedController());
    QVERIFY2(panel_->gainsText().contains("defaults"), qPrintable(panel_->gainsText()));
    const navigation::CorridorCenteringSettings defaults;
    QCOMPARE(panel_->runA()->gain(0), defaults.lateralGain);
    panel_->setGainsB(defaults.lateralGain * 2.5, defaults.headingGain);
    runToEnd();
    const int n = panel_->seriesA()->count();
    const double d = maxAbsDifference(panel_->seriesA(), panel_->seriesB());
    qInfo("by hand, defaults vs k_y x 2.5: %d steps, max |omega_B - omega_A| %.3f rad/s", n, d);
    QVERIFY(n >= 20);
    QVERIFY(d > 0.0 && d < 1e9);  // both controllers ran on the recorded frames

    // Another controller's recording: refused, naming the manifest and the controller.
    const fs::path other = work / "other";
    fs::copy(byHand, other, fs::copy_options::recursive);
    {
      const auto manifest = other / recording::kManifestFile;
      std::ifstream in(manifest);
      auto m = nlohmann::json::parse(in);
      m["run"] = {{"controller", "visual_homing"}};
      std::ofstream(manifest) << m.dump(2);
    }
    QVERIFY(!panel_->openRecording(other));
    QVERIFY2(panel_->lastError().contains("manifest.json") &&
                 panel_->lastError().contains("visual_homing"),
             qPrintable(panel_->lastError()));
    QVERIFY(panel_->runA());  // the open replay stays
    QCOMPARE(panel_->recording()->folder(), byHand);
  }

  void aDockingRunReplaysWithItsOwnGains() {
    // The docking leg (homing controller (a) with gaze control), 4 s of it: A reproduces the
    // recorded outputs; B with k_bearing doubled turns otherwise.
    const fs::path work = fs::path(tmp_.path().toStdString());
    bench::DockingRecordOptions o;
    o.folder = work / "dock";
    o.worldFile = visnav::build_paths::sourcePath("/resources/worlds/default.json");
    o.workDir = work / "dock-work";
    o.seconds = 4.0;
    bench::recordDockingRun(o);
    panel_->setSpeed(0);
    QVERIFY2(panel_->openRecording(o.folder), qPrintable(panel_->lastError()));
    QVERIFY2(panel_->gainsText().startsWith("docking (a): k1 0.3, k_bearing 1.5"),
             qPrintable(panel_->gainsText()));
    const double kBearing = panel_->runA()->gain(1);
    panel_->setGainsB(panel_->runA()->gain(0), 2 * kBearing);
    QCOMPARE(panel_->runB()->gain(1), 2 * kBearing);
    runToEnd();
    const auto rec = recording::Recording::open(o.folder);
    const auto a = panel_->runA()->outputs();
    QCOMPARE(a.size(), rec->telemetry().size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      QCOMPARE(a[i].t, rec->telemetry()[i].t);
      QCOMPARE(a[i].twist.omega, rec->telemetry()[i].twist.omega);
    }
    const double d = maxAbsDifference(panel_->seriesA(), panel_->seriesB());
    qInfo("docking, k_bearing %.2f vs %.2f: %zu steps, max |omega_B - omega_A| %.3f rad/s",
          kBearing, 2 * kBearing, a.size(), d);
    QVERIFY(d > 0.005 && d < 1e9);
  }

  void badRecordingIsNamed() {
    const auto empty = fs::path(tmp_.path().toStdString()) / "empty";
    fs::create_directories(empty);
    QVERIFY(!panel_->openRecording(empty));
    QVERIFY2(panel_->lastError().contains("manifest.json"), qPrintable(panel_->lastError()));
    QVERIFY(panel_->runA());  // the open replay stays
  }

  void cleanupTestCase() { panel_.reset(); }
};

QTEST_MAIN(TestReplayPanel)
#include "test_replay_panel.moc"
