// opencv-camera plugin: recordings replayed against the engine's clock with their timestamps,
// calibration from the file, and every bad input refused naming the setting or the file.
#include <QTemporaryDir>
#include <QtTest>

#include "recording_fixture.h"
#include "visnav/engine/engine.h"
#include "visnav/hardware/plugin_registry.h"
#include "visnav_build_paths.h"

using namespace visnav;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {
const fs::path kPlugin =
    fs::path(visnav::build_paths::pluginDir()) / "libvisnav-plugin-opencv-camera.so";

std::shared_ptr<hardware::Camera> open(const std::string& settings,
                                       hardware::ProviderHandle& keep) {
  keep = hardware::PluginRegistry::createFromFile(kPlugin, settings);
  return keep->cameras().at(0);
}

QString errorOf(const std::string& settings) {
  try {
    hardware::PluginRegistry::createFromFile(kPlugin, settings);
  } catch (const hardware::PluginError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

hardware::Time at(double s) {
  return hardware::fromSeconds(s);
}
}  // namespace

class TestOpencvCamera : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  fs::path dir() const { return tmp_.path().toStdString(); }

 private slots:
  void folderReplaysWithItsTimestamps() {
    const auto folder = dir() / "timed";
    // Irregular times, as a real recording has: 0, 0.1, 0.25, 0.3, 0.7 s after a 100 s offset.
    fixture::writeFolder(folder, 5, {100.0, 100.1, 100.25, 100.3, 100.7});
    hardware::ProviderHandle keep;
    auto cam = open(fixture::settings(folder, fixture::writeCalibration(dir())), keep);
    QCOMPARE(cam->name(), std::string("pantilt"));
    QCOMPARE(cam->intrinsics().fx, 150.0);
    QCOMPARE(cam->intrinsics().width, fixture::kW);
    // The first grab (engine time 2 s) starts the replay; then each grab gets the newest image
    // whose recording time has come, stamped on the engine's clock.
    const std::vector<std::pair<double, int>> expect{{2.0, 0},  {2.05, 0}, {2.1, 1}, {2.26, 2},
                                                     {2.31, 3}, {2.69, 3}, {2.7, 4}};
    for (const auto& [t, index] : expect) {
      const auto f = cam->grab(at(t));
      QCOMPARE(fixture::indexOf(f.image), index);
      QCOMPARE(f.image.type(), CV_8UC3);
      const double recorded[] = {0, 0.1, 0.25, 0.3, 0.7};
      QVERIFY(std::abs(hardware::toSeconds(f.stamp) - (2.0 + recorded[index])) < 1e-6);
      QCOMPARE(f.sequence, std::uint64_t(index));
    }
    // Past the end (+ stale_ms): a clear device error, which stops the robot.
    try {
      cam->grab(at(3.5));
      QFAIL("grab after the end of the recording returned an image");
    } catch (const std::exception& e) {
      QVERIFY2(QString(e.what()).contains("end of the recording"), e.what());
    }
  }

  void folderWithoutTimestampsUsesFps() {
    const auto folder = dir() / "plain";
    fixture::writeFolder(folder, 4);
    hardware::ProviderHandle keep;
    auto cam =
        open(fixture::settings(folder, fixture::writeCalibration(dir()), {{"fps", 10}}), keep);
    QCOMPARE(fixture::indexOf(cam->grab(at(0)).image), 0);
    QCOMPARE(fixture::indexOf(cam->grab(at(0.15)).image), 1);
    QCOMPARE(fixture::indexOf(cam->grab(at(0.31)).image), 3);
  }

  void loopStartsAgain() {
    const auto folder = dir() / "loop";
    fixture::writeFolder(folder, 3);
    hardware::ProviderHandle keep;
    auto cam = open(
        fixture::settings(folder, fixture::writeCalibration(dir()), {{"fps", 10}, {"loop", true}}),
        keep);
    QCOMPARE(fixture::indexOf(cam->grab(at(0)).image), 0);
    QCOMPARE(fixture::indexOf(cam->grab(at(0.25)).image), 2);
    QCOMPARE(fixture::indexOf(cam->grab(at(0.31)).image), 0);  // frame 3 = frame 0 again
    QCOMPARE(fixture::indexOf(cam->grab(at(0.41)).image), 1);
    QVERIFY(cam->grab(at(5.0)).image.data);  // never ends
  }

  void videoFileReplaysAtItsFrameRate() {
    const auto video = dir() / "clip.avi";
    if (!fixture::writeVideo(video, 10, 20.0)) QSKIP("this OpenCV has no MJPEG writer");
    hardware::ProviderHandle keep;
    auto cam = open(fixture::settings(video, fixture::writeCalibration(dir())), keep);
    QCOMPARE(fixture::indexOf(cam->grab(at(1.0)).image), 0);
    QCOMPARE(fixture::indexOf(cam->grab(at(1.0 + 0.26)).image), 5);  // 20 fps: frame 5 at 0.25 s
    QCOMPARE(fixture::indexOf(cam->grab(at(1.0 + 0.45)).image), 9);
  }

  void omniImageIsCentredOnTheMirror() {
    // A 200 x 150 camera image with the mirror's centre marked at (120, 70): with
    // mirror.centre the camera delivers the mirror.size square with the mark at its centre.
    const auto folder = dir() / "omni";
    fs::create_directories(folder);
    cv::Mat raw(150, 200, CV_8UC3, cv::Scalar::all(40));
    raw.at<cv::Vec3b>(70, 120) = cv::Vec3b(255, 255, 255);
    QVERIFY(cv::imwrite((folder / "0001.png").string(), raw));
    const nlohmann::json omni = {
        {"kind", "omni"}, {"name", "omni"}, {"width", 200}, {"height", 150}};
    auto centred = omni;
    centred["mirror"] = {{"size", 65}, {"h", 20}, {"centre", {120, 70}}};
    hardware::ProviderHandle keep;
    auto cam = open(fixture::settings(folder, {}, centred), keep);
    const cv::Mat im = cam->grab(at(0.0)).image;
    QCOMPARE(im.cols, 65);
    QCOMPARE(im.rows, 65);
    QCOMPARE(cam->omniModel().centre(), 32.0);
    QCOMPARE(im.at<cv::Vec3b>(32, 32), cv::Vec3b(255, 255, 255));
    QCOMPARE(cv::countNonZero(im.reshape(1) == 255), 3);
    // Near the border the square leaves the image: black there.
    centred["mirror"]["centre"] = {5, 70};
    auto edge = open(fixture::settings(folder, {}, centred), keep);
    const cv::Mat e = edge->grab(at(0.0)).image;
    QCOMPARE(e.at<cv::Vec3b>(32, 0), cv::Vec3b(0, 0, 0));
    QCOMPARE(e.at<cv::Vec3b>(32, 64), cv::Vec3b(40, 40, 40));
    // Negative controls: without the centre the 200 x 150 image is refused (not 65 x 65), and
    // a centre outside the image names the setting.
    auto plain = omni;
    plain["mirror"] = {{"size", 65}, {"h", 20}};
    QVERIFY(errorOf(fixture::settings(folder, {}, plain)).contains("200x150"));
    centred["mirror"]["centre"] = {250, 70};
    QVERIFY(errorOf(fixture::settings(folder, {}, centred)).contains("settings.mirror.centre"));
  }

  void badSettingsAreRefusedNamingTheField() {
    const auto folder = dir() / "bad";
    fixture::writeFolder(folder, 2);
    const auto cal = fixture::writeCalibration(dir());
    QVERIFY(errorOf(fixture::settings(folder, {})).contains("settings.calibration"));
    QVERIFY(errorOf(fixture::settings(folder, cal, {{"exposure", 3}}))
                .contains("settings.exposure: unknown"));
    QVERIFY(errorOf(fixture::settings(folder, cal, {{"fps", -1}})).contains("settings.fps"));
    QVERIFY(errorOf(fixture::settings(dir() / "nope", cal))
                .contains("nope: no such device, file or folder"));
    QVERIFY(
        errorOf(fixture::settings(folder, cal, {{"kind", "fisheye"}})).contains("settings.kind"));
    QVERIFY(errorOf(fixture::settings(folder, cal, {{"mirror", {{"h", 100}}}}))
                .contains("settings.mirror"));
    QVERIFY(errorOf("[1, 2]").contains("settings: expected a JSON object"));
    QVERIFY(errorOf("{\"source\": ").contains("not JSON"));
    // A calibration file with a missing field: the vision loader names the file and the field.
    const auto broken = dir() / "broken.yaml";
    {
      cv::FileStorage fs(broken.string(), cv::FileStorage::WRITE);
      fs << "image_width" << 160 << "image_height" << 120;
    }
    const auto e = errorOf(fixture::settings(folder, broken));
    QVERIFY2(e.contains("broken.yaml") && e.contains("camera_matrix"), qPrintable(e));
  }

  void wrongImagesAreRefusedNamingTheFile() {
    // The recording is 160x120, the calibration says 320x240: refused at open, naming the file.
    const auto folder = dir() / "size";
    fixture::writeFolder(folder, 2);
    const auto e =
        errorOf(fixture::settings(folder, fixture::writeCalibration(dir() / "..", 320, 240)));
    QVERIFY2(e.contains("img000.png") && e.contains("160x120") && e.contains("320x240"),
             qPrintable(e));
    // An undecodable image mid-recording: a device error naming it.
    const auto corrupt = dir() / "corrupt";
    fixture::writeFolder(corrupt, 3);
    { std::ofstream(corrupt / "img001.png", std::ios::trunc) << "not a png"; }
    QVERIFY(errorOf(fixture::settings(corrupt, fixture::writeCalibration(dir())))
                .contains("img001.png: cannot decode"));
  }

  void missingDeviceIsNamed() {
    const auto e = errorOf(fixture::settings("/dev/video97", fixture::writeCalibration(dir())));
    QVERIFY2(e.contains("/dev/video97"), qPrintable(e));
  }

  void endOfRecordingStopsTheEngine() {
    // In the engine the camera's error is a device fault: a safe stop naming the camera, once
    // the last image (0.4 s) is older than stale_ms (0.5 s) — not before.
    const auto folder = dir() / "engine";
    fixture::writeFolder(folder, 5);
    const auto settings =
        fixture::settings(folder, fixture::writeCalibration(dir()), {{"fps", 10}});
    auto run = [&](double seconds) {
      engine::EngineConfig cfg;
      cfg.stopAfter = hardware::fromSeconds(seconds);
      engine::Engine eng(cfg, std::make_shared<hardware::SimulatedClock>(),
                         engine::DeviceSet::fromProvider(
                             hardware::PluginRegistry::createFromFile(kPlugin, settings)));
      eng.start();
      eng.waitUntilStopped();
      return eng.telemetry();
    };
    const auto early = run(0.85);
    QVERIFY2(!early->safeStop, early->stopReason.c_str());
    QCOMPARE(early->frames.at(0).frame.sequence, std::uint64_t(4));
    const auto late = run(1.0);
    QVERIFY(late->safeStop);
    QVERIFY2(
        QString::fromStdString(late->stopReason).contains("camera pantilt: end of the recording"),
        late->stopReason.c_str());
  }
};

QTEST_APPLESS_MAIN(TestOpencvCamera)
#include "test_opencv_camera.moc"
