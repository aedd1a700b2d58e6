// Recording and replay (issue 9 "Recording and replay", measured acceptance: "replaying a
// recorded simulator run reproduces the live controller outputs within floating-point
// tolerance; replaying with a changed gain changes them"). One seeded corridor-centering run
// (rendered, lock-step, through the engine's devices) is recorded once; every case reads it.

#include <QTemporaryDir>
#include <QtTest>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "recorded_corridor.h"
#include "visnav/hardware/plugin_registry.h"
#include "visnav/recording/recorder.h"
#include "visnav/recording/recording.h"
#include "visnav/recording/replay_clock.h"
#include "visnav/recording/replay_provider.h"
#include "visnav_build_paths.h"

using namespace visnav;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> readLines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

void writeLines(const fs::path& file, const std::vector<std::string>& lines) {
  std::ofstream out(file);
  for (const auto& l : lines) out << l << '\n';
}

std::string openError(const fs::path& folder) {
  try {
    recording::Recording::open(folder);
  } catch (const recording::RecordingError& e) {
    return e.what();
  }
  return {};
}

std::uint64_t folderBytes(const fs::path& folder) {
  std::uint64_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(folder))
    if (e.is_regular_file()) n += e.file_size();
  return n;
}

}  // namespace

class TestRecording : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  fs::path folder_;
  nlohmann::json summary_;

  /// A copy of the recording to damage.
  fs::path copyRecording(const std::string& name) {
    const auto dst = fs::path(tmp_.path().toStdString()) / name;
    fs::copy(folder_, dst, fs::copy_options::recursive);
    return dst;
  }

 private slots:
  void initTestCase() {
    cv::setNumThreads(2);
    folder_ = fs::path(tmp_.path().toStdString()) / "corridor";
    bench::CorridorRecordOptions o;
    o.folder = folder_;
    o.paths = {visnav::build_paths::sourcePath("/resources/worlds/default.json"),
               visnav::build_paths::sourcePath("/resources/textures"), tmp_.path().toStdString()};
    o.offset = 0.4;
    o.seconds = 3.0;
    o.seed = 3;
    const auto t0 = std::chrono::steady_clock::now();
    summary_ = bench::recordCorridorRun(o);
    qInfo("recorded in %.1f s: %s",
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
          summary_.dump().c_str());
  }

  void recordingHoldsTheRun() {
    const auto r = recording::Recording::open(folder_);
    QVERIFY(r->complete());
    QCOMPARE(r->droppedFrames(), std::uint64_t(0));
    QCOMPARE(summary_["frames_dropped"].get<int>(), 0);
    // 3 s at 30 Hz: one odometry sample and one twist command per cycle; cameras at 10 Hz.
    QVERIFY2(r->odometry().size() >= 89, qPrintable(QString::number(r->odometry().size())));
    QVERIFY(r->twists().size() >= 89);
    QVERIFY(r->frames("omni").size() >= 29 && r->frames("pantilt").size() >= 29);
    QVERIFY(r->telemetry().size() >= 29);
    QCOMPARE(r->manifest().cameras.size(), std::size_t(2));
    QCOMPARE(r->manifest().period, hardware::Duration(33'333'333));
    // The size the recorder reports while recording is what is on disk.
    QCOMPARE(summary_["bytes"].get<std::uint64_t>(), folderBytes(folder_));
    // The controller acted: corridor centering won and turned the robot.
    double maxOmega = 0;
    for (const auto& t : r->twists()) maxOmega = std::max(maxOmega, std::abs(t.twist.omega));
    QVERIFY2(maxOmega > 0.05, qPrintable(QString::number(maxOmega)));
    QCOMPARE(QString::fromStdString(r->telemetry().back().source), QString("corridor centering"));
  }

  void replayReproducesTheCommands() {
    bench::CorridorReplayOptions o;
    o.folder = folder_;
    const auto r = bench::replayCorridorRun(o);
    qInfo("replay: %s", bench::toJson(r).dump().c_str());
    const auto rec = recording::Recording::open(folder_);
    QVERIFY2(r.stopReason.empty(), r.stopReason.c_str());
    QCOMPARE(r.commands.twists, rec->twists().size());
    QVERIFY(r.commands.rates >= 89);
    QVERIFY2(r.commands.maxAbs() <= 1e-9, qPrintable(QString::number(r.commands.maxAbs())));
    QVERIFY(r.commands.recordedMaxOmega > 0.05);
    QCOMPARE(r.steps, rec->telemetry().size());
    QCOMPARE(r.layerMismatches, std::size_t(0));
    QVERIFY(r.maxAbsOutputOmega <= 1e-9 && r.maxAbsOutputV <= 1e-9);
    QVERIFY(r.framesReplayed >= 58);
  }

  void changedGainChangesTheCommands() {
    // Negative control: the replay recomputes. k_y of eq. 3.1 tripled changes omega by more
    // than 0.02 rad/s somewhere (the recorded run turns up to the 0.4 rad/s limit).
    bench::CorridorReplayOptions o;
    o.folder = folder_;
    o.lateralGain = 3.9;
    const auto r = bench::replayCorridorRun(o);
    qInfo("replay with k_y 3.9: %s", bench::toJson(r).dump().c_str());
    QVERIFY2(r.commands.maxAbsOmega > 0.02, qPrintable(QString::number(r.commands.maxAbsOmega)));
    QVERIFY(r.maxAbsOutputOmega > 0.02);
    QCOMPARE(r.commands.maxAbsV, 0.0);  // the constant translational velocity stays
  }

  void seekLandsOnTheRecordedSample() {
    const auto rec = recording::Recording::open(folder_);
    recording::ReplayProvider provider(rec);
    auto base = provider.mobileBase();
    std::shared_ptr<hardware::Camera> omni;
    for (const auto& c : provider.cameras())
      if (c->name() == "omni") omni = c;
    QVERIFY(base && omni);
    for (double s : {0.0, 0.4, 1.0, 1.2345, 2.0, 2.999, 10.0}) {
      const auto t = hardware::fromSeconds(s);
      // Brute force: the last sample at or before t.
      std::size_t expected = 0;
      for (std::size_t i = 0; i < rec->odometry().size(); ++i)
        if (rec->odometry()[i].t <= t) expected = i;
      QCOMPARE(recording::sampleAt(rec->odometry(), t).value(), expected);
      QCOMPARE(base->readOdometry(t).stamp, rec->odometry()[expected].odometry.stamp);
      const auto& frames = rec->frames("omni");
      std::size_t f = 0;
      for (std::size_t i = 0; i < frames.size(); ++i)
        if (frames[i].t <= t) f = i;
      const auto frame = omni->grab(t);
      QCOMPARE(frame.sequence, frames[f].sequence);
      QCOMPARE(frame.stamp, frames[f].stamp);
    }
    QVERIFY(!recording::sampleAt(rec->odometry(), hardware::Time(-1)));
    // A replay that seeks starts at the recorded cycle at or before the time, and the first
    // command it sends is that cycle's.
    bench::CorridorReplayOptions o;
    o.folder = folder_;
    o.seekSeconds = 1.51;
    const auto r = bench::replayCorridorRun(o);
    QCOMPARE(r.startSeconds, hardware::toSeconds(rec->odometry()[45].t));  // 45 x 33.3 ms = 1.5 s
    QVERIFY(r.cycles >= 44 && r.cycles <= 46);
  }

  void aRecordedCameraIsAnOpencvCameraImageFolder() {
    // A camera folder of a recording is an opencv-camera image folder (timestamps.txt + PNG):
    // a hardware profile can replay it with that plugin, pixel for pixel.
    const auto rec = recording::Recording::open(folder_);
    const nlohmann::json settings{
        {"name", "omni"}, {"kind", "omni"}, {"source", (folder_ / "cameras/omni").string()}};
    auto provider = hardware::PluginRegistry::createFromFile(
        fs::path(visnav::build_paths::pluginDir()) / "libvisnav-plugin-opencv-camera.so",
        settings.dump());
    QCOMPARE(provider->cameras().size(), std::size_t(1));
    auto camera = provider->cameras()[0];
    const auto& frames = rec->frames("omni");
    const auto first = camera->grab(hardware::Time(0));
    QCOMPARE(cv::norm(first.image, rec->loadImage("omni", frames.front()), cv::NORM_INF), 0.0);
    // One recorded frame interval later the plugin hands out the next recorded image.
    std::size_t next = 1;
    while (frames[next].file == frames[0].file) ++next;
    const auto later = camera->grab(frames[next].stamp - frames[0].stamp);
    QCOMPARE(cv::norm(later.image, rec->loadImage("omni", frames[next]), cv::NORM_INF), 0.0);
    QVERIFY(cv::norm(later.image, first.image, cv::NORM_INF) > 0);  // the robot moved
  }

  void damagedRecordingsNameTheFileAndLine() {
    const auto dir = copyRecording("damaged");
    const auto index = dir / "index.jsonl";
    const auto lines = readLines(index);
    // A line that is not JSON.
    auto bad = lines;
    bad[4] = "{\"type\": \"odometry\", \"t\": 12";
    writeLines(index, bad);
    auto e = openError(dir);
    QVERIFY2(e.find("index.jsonl:5: not a JSON line") != std::string::npos, e.c_str());
    // A missing field.
    bad = lines;
    std::size_t odo = 0;
    while (lines[odo].find("\"type\":\"odometry\"") == std::string::npos) ++odo;
    const auto pos = bad[odo].find("\"theta\"");
    bad[odo].replace(pos, 7, "\"thetA\"");
    writeLines(index, bad);
    e = openError(dir);
    const auto where = "index.jsonl:" + std::to_string(odo + 1) + ": field \"theta\" is missing";
    QVERIFY2(e.find(where) != std::string::npos, e.c_str());
    // A frame file that is gone.
    writeLines(index, lines);
    const auto rec = recording::Recording::open(dir);
    const auto& frame = rec->frames("omni")[7];
    fs::remove(dir / frame.file);
    e = openError(dir);
    const auto missing = "index.jsonl:" + std::to_string(frame.line) + ": " + frame.file;
    QVERIFY2(e.find(missing) != std::string::npos && e.find("no such file") != std::string::npos,
             e.c_str());
    // A frame file that does not decode: the replayed camera faults, the engine stops safely and
    // the reason names the file and its index line.
    std::ofstream(dir / frame.file) << "not a png";
    bench::CorridorReplayOptions o;
    o.folder = dir;
    const auto r = bench::replayCorridorRun(o);
    QVERIFY2(r.stopReason.find(frame.file) != std::string::npos &&
                 r.stopReason.find("cannot decode") != std::string::npos,
             r.stopReason.c_str());
    // No manifest.
    fs::remove(dir / "manifest.json");
    e = openError(dir);
    QVERIFY2(e.find("manifest.json: missing") != std::string::npos, e.c_str());
    QVERIFY(openError(dir / "nothing").find("no such folder") != std::string::npos);
  }

  void nonEmptyFolderIsRefused() {
    try {
      recording::Recorder r(folder_, {});
      QFAIL("recorded into a non-empty folder");
    } catch (const recording::RecordingError& e) {
      QVERIFY2(std::string(e.what()).find("not empty") != std::string::npos, e.what());
    }
  }

  void fullQueueDropsFramesAndCountsThem() {
    const auto dir = fs::path(tmp_.path().toStdString()) / "queue";
    recording::RecordingManifest m;
    m.cameras.push_back({"cam", hardware::CameraKind::Perspective, {}, {}});
    m.cameras[0].intrinsics.width = 640;
    m.cameras[0].intrinsics.height = 480;
    recording::RecorderOptions options;
    options.frameQueue = 2;
    const int n = 100;
    std::vector<cv::Mat> images;
    cv::RNG rng(5);
    for (int i = 0; i < 4; ++i) {
      cv::Mat img(480, 640, CV_8UC3);
      rng.fill(img, cv::RNG::UNIFORM, 0, 255);  // noise: slow to compress
      images.push_back(img);
    }
    recording::RecorderStatus status;
    {
      recording::Recorder rec(dir, m, options);
      const auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; i < n; ++i)
        rec.frame("cam", {images[i % 4], hardware::Time(i * 1000), std::uint64_t(i)},
                  hardware::Time(i * 1000));
      const double pushMs =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      qInfo("%d frames queued in %.2f ms (the caller never waits for the disk)", n, pushMs);
      QVERIFY(rec.status().queuedFrames <= 2);
      rec.close();
      status = rec.status();
    }
    qInfo("written %llu, dropped %llu", (unsigned long long)status.framesWritten,
          (unsigned long long)status.framesDropped);
    QVERIFY(status.framesDropped > 0);
    QCOMPARE(status.framesWritten + status.framesDropped, std::uint64_t(n));
    const auto r = recording::Recording::open(dir);
    QCOMPARE(r->droppedFrames(), status.framesDropped);
    QCOMPARE(r->frames("cam").size(), std::size_t(status.framesWritten));
    // Lossless: the replayed pixels are the recorded ones.
    const auto& f = r->frames("cam").front();
    const cv::Mat back = r->loadImage("cam", f);
    QCOMPARE(cv::norm(back, images[f.sequence % 4], cv::NORM_INF), 0.0);
    // Negative control of the count: with room for every frame nothing is dropped.
    const auto dir2 = fs::path(tmp_.path().toStdString()) / "queue2";
    options.frameQueue = n;
    {
      recording::Recorder rec(dir2, m, options);
      for (int i = 0; i < 10; ++i)
        rec.frame("cam", {images[i % 4], hardware::Time(i), std::uint64_t(i)}, hardware::Time(i));
      rec.close();
      QCOMPARE(rec.status().framesDropped, std::uint64_t(0));
      QCOMPARE(rec.status().framesWritten, std::uint64_t(10));
    }
  }

  void replayClockPacesPausesAndSteps() {
    using recording::ReplayClock;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             ReplayClock(ReplayClock::Mode::Paced, hardware::Time(0), 9.0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             ReplayClock(ReplayClock::Mode::Paced, hardware::Time(0), 0.2));
    // 4x: 400 ms of recorded time in about 100 ms of wall time.
    ReplayClock fast(ReplayClock::Mode::Paced, hardware::Time(0), 4.0);
    auto t0 = std::chrono::steady_clock::now();
    fast.sleepUntil(hardware::fromSeconds(0.4));
    const double wallMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    QVERIFY2(wallMs >= 95 && wallMs < 300, qPrintable(QString::number(wallMs)));
    // Paused: time stands still and sleepUntil waits until step() lets one cycle through.
    ReplayClock clock(ReplayClock::Mode::LockStep, hardware::fromSeconds(2.0));
    clock.pause();
    std::atomic<bool> returned{false};
    std::thread engine([&] {
      clock.sleepUntil(hardware::fromSeconds(2.1));
      returned = true;
    });
    std::this_thread::sleep_for(50ms);
    QVERIFY(!returned.load());
    QCOMPARE(clock.now(), hardware::fromSeconds(2.0));
    clock.step();
    engine.join();
    QVERIFY(returned.load());
    QCOMPARE(clock.now(), hardware::fromSeconds(2.1));
    // close() releases a paused engine for good.
    std::thread stuck([&] { clock.sleepUntil(hardware::fromSeconds(3.0)); });
    std::this_thread::sleep_for(20ms);
    clock.close();
    stuck.join();
  }
};

QTEST_MAIN(TestRecording)
#include "test_recording.moc"
