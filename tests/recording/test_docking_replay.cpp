// A recorded docking run replayed (issue 9 "Recording and replay": "replaying a recorded
// simulator run reproduces the live controller outputs within floating-point tolerance;
// replaying with a changed gain changes them"), for visual homing: the final docking leg with
// controller (a) on the station's markers and gaze control of the pan-tilt (sec. 4.4.1),
// rendered, lock-step, recorded once; the replay rebuilds the controller from the manifest
// alone (bench/recorded_docking.h).

#include <QTemporaryDir>
#include <QtTest>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "recorded_docking.h"
#include "visnav/recording/recording.h"
#include "visnav_build_paths.h"

using namespace visnav;
namespace fs = std::filesystem;

namespace {

std::string replayError(const bench::DockingReplayOptions& o) {
  try {
    bench::replayDockingRun(o);
  } catch (const recording::RecordingError& e) {
    return e.what();
  }
  return {};
}

}  // namespace

class TestDockingReplay : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  fs::path folder_;
  nlohmann::json summary_;

  /// A copy of the recording whose manifest's run is edited by `edit`.
  fs::path withRun(const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
    const auto dst = fs::path(tmp_.path().toStdString()) / name;
    fs::copy(folder_, dst, fs::copy_options::recursive);
    nlohmann::json m;
    std::ifstream(dst / recording::kManifestFile) >> m;
    edit(m["run"]);
    std::ofstream(dst / recording::kManifestFile) << m.dump(2);
    return dst;
  }

 private slots:
  void initTestCase() {
    cv::setNumThreads(2);
    folder_ = fs::path(tmp_.path().toStdString()) / "docking";
    bench::DockingRecordOptions o;
    o.folder = folder_;
    o.worldFile = visnav::build_paths::sourcePath("/resources/worlds/default.json");
    o.workDir = fs::path(tmp_.path().toStdString()) / "work";
    o.seed = 2;
    o.lateral = 0.12;
    o.headingDeg = 6.0;
    const auto t0 = std::chrono::steady_clock::now();
    summary_ = bench::recordDockingRun(o);
    qInfo("recorded in %.1f s: %s",
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
          summary_.dump().c_str());
  }

  void recordingHoldsTheRun() {
    QCOMPARE(QString::fromStdString(summary_["outcome"].get<std::string>()), QString("docked"));
    QVERIFY(std::abs(summary_["lateral_error_m"].get<double>()) < 0.02);
    const auto r = recording::Recording::open(folder_);
    QVERIFY(r->complete());
    QCOMPARE(r->droppedFrames(), std::uint64_t(0));
    QVERIFY(bench::isDockingRecording(folder_));
    // The controller acted: it turned the base and drove the head.
    QVERIFY2(r->telemetry().size() >= 20, qPrintable(QString::number(r->telemetry().size())));
    double maxOmega = 0, maxPanRate = 0;
    int gazeSteps = 0;
    for (const auto& t : r->telemetry()) gazeSteps += t.drivesPanTilt ? 1 : 0;
    for (const auto& t : r->twists()) maxOmega = std::max(maxOmega, std::abs(t.twist.omega));
    for (const auto& p : r->rates()) maxPanRate = std::max(maxPanRate, std::abs(p.pan));
    QVERIFY2(maxOmega > 0.02, qPrintable(QString::number(maxOmega)));
    QVERIFY2(maxPanRate > 0.01, qPrintable(QString::number(maxPanRate)));
    QVERIFY(gazeSteps > 10);
    QCOMPARE(QString::fromStdString(r->telemetry().back().source), QString("docking"));
  }

  void replayReproducesTheCommands() {
    bench::DockingReplayOptions o;
    o.folder = folder_;
    const auto r = bench::replayDockingRun(o);
    qInfo("replay: %s", bench::toJson(r).dump().c_str());
    const auto rec = recording::Recording::open(folder_);
    QVERIFY2(r.stopReason.empty(), r.stopReason.c_str());
    QCOMPARE(r.commands.twists, rec->twists().size());
    QVERIFY(r.commands.rates > 20);
    QCOMPARE(r.steps, rec->telemetry().size());
    QVERIFY2(r.reproduced(1e-9),
             qPrintable(QString("commands %1, outputs v %2 omega %3 pan %4 tilt %5, layers %6")
                            .arg(r.commands.maxAbs())
                            .arg(r.maxAbsOutputV)
                            .arg(r.maxAbsOutputOmega)
                            .arg(r.maxAbsOutputPan)
                            .arg(r.maxAbsOutputTilt)
                            .arg(r.layerMismatches)));
  }

  void changedGainChangesTheCommands() {
    // Negative control: the replay recomputes. k1 of eq. 4.14 x 1.5 changes v somewhere.
    bench::DockingReplayOptions o;
    o.folder = folder_;
    o.set = {{"k1", 0.45}};
    const auto r = bench::replayDockingRun(o);
    qInfo("replay with k1 0.45: %s", bench::toJson(r).dump().c_str());
    QCOMPARE(r.controller.k1, 0.45);
    QVERIFY2(r.commands.maxAbsV > 0.01, qPrintable(QString::number(r.commands.maxAbsV)));
    QVERIFY(r.maxAbsOutputV > 0.01);
    QVERIFY(!r.reproduced(1e-9));
  }

  void badRunsAreRefusedNamingTheField() {
    bench::DockingReplayOptions o;
    o.folder = folder_;
    o.set = {{"k_one", 1.0}};
    auto e = replayError(o);
    QVERIFY2(e.find("manifest.json") != std::string::npos, e.c_str());
    QVERIFY2(
        e.find("no number \"k_one\"") != std::string::npos && e.find("k1,") != std::string::npos,
        e.c_str());
    o.set.clear();
    o.folder = withRun("no-template", [](nlohmann::json& run) { run.erase("template"); });
    e = replayError(o);
    QVERIFY2(e.find("manifest.json: run:") != std::string::npos &&
                 e.find("template") != std::string::npos,
             e.c_str());
    o.folder = withRun("other", [](nlohmann::json& run) { run["controller"] = "other"; });
    QVERIFY(!bench::isDockingRecording(o.folder));
    e = replayError(o);
    QVERIFY2(e.find("run.controller is \"other\"") != std::string::npos, e.c_str());
    o.folder = withRun("no-camera", [](nlohmann::json& run) { run["camera"] = "left"; });
    e = replayError(o);
    QVERIFY2(e.find("run.camera \"left\"") != std::string::npos, e.c_str());
  }
};

QTEST_MAIN(TestDockingReplay)
#include "test_docking_replay.moc"
