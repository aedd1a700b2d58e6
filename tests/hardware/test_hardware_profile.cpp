// Hardware profiles: parsed strictly with errors naming the field, and assembled into one device
// set from several plugins (a recorded camera on the simulated base), roles checked.
#include <QTemporaryDir>
#include <QtTest>

#include "recording_fixture.h"
#include "visnav/engine/engine.h"
#include "visnav/hardware/hardware_profile.h"
#include "visnav/hardware/plugin_registry.h"
#include "visnav_build_paths.h"

using namespace visnav;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {
QString parseError(const nlohmann::json& j) {
  try {
    hardware::parseHardwareProfile(j.dump(), "lab.json");
  } catch (const hardware::ProfileError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

nlohmann::json entry(const std::string& plugin, nlohmann::json provides = nullptr) {
  nlohmann::json e{{"plugin", plugin}, {"settings", nlohmann::json::object()}};
  if (!provides.is_null()) e["provides"] = provides;
  return e;
}

std::string worldFile() {
  return std::string(visnav::build_paths::sourceDir()) + "/resources/worlds/default.json";
}

hardware::ProviderHandle plugin(const std::string& name, const std::string& settings) {
  return hardware::PluginRegistry::createFromFile(
      fs::path(visnav::build_paths::pluginDir()) / ("libvisnav-plugin-" + name + ".so"), settings);
}
}  // namespace

class TestHardwareProfile : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;

 private slots:
  void validProfileRoundTrips() {
    const nlohmann::json j{
        {"name", "lab"},
        {"devices",
         {entry("opencv-camera", {"camera:pantilt"}), entry("sim-osg", {"base", "pantilt"})}}};
    const auto p = hardware::parseHardwareProfile(j.dump(), "lab.json");
    QCOMPARE(p.name, std::string("lab"));
    QCOMPARE(p.devices.size(), std::size_t(2));
    QCOMPARE(p.devices[1].provides->at(1), std::string("pantilt"));
    const auto again = hardware::parseHardwareProfile(hardware::toJson(p), "again.json");
    QCOMPARE(again.devices[0].plugin, std::string("opencv-camera"));
    QCOMPARE(again.devices[0].settingsJson, p.devices[0].settingsJson);
  }

  void badProfilesNameTheField() {
    QVERIFY(parseError({{"name", "x"}}).contains("lab.json: devices: expected a non-empty list"));
    QVERIFY(parseError({{"devices", {entry("")}}}).contains("devices[0].plugin"));
    QVERIFY(parseError({{"devices", {entry("a", {"arm"})}}})
                .contains("devices[0].provides[0]: unknown role"));
    QVERIFY(parseError({{"devices", {entry("a", {"base"}), entry("b", {"base"})}}})
                .contains("devices[1].provides[0]: base is already provided"));
    QVERIFY(
        parseError({{"devices", {entry("a")}}, {"colour", 1}}).contains("colour: unknown field"));
    auto noObject = entry("a");
    noObject["settings"] = 3;
    QVERIFY(
        parseError({{"devices", {noObject}}}).contains("devices[0].settings: expected an object"));
    QVERIFY(parseError(nlohmann::json::array()).contains("expected a JSON object"));
    try {
      hardware::loadHardwareProfile(fs::path(tmp_.path().toStdString()) / "missing.json");
      QFAIL("missing file accepted");
    } catch (const hardware::ProfileError& e) {
      QVERIFY(QString(e.what()).contains("missing.json: cannot read"));
    }
  }

  void recordedCameraOnTheSimulatedBase() {
    // The sim-osg plugin gives base + pan-tilt (no rendering), opencv-camera the pan-tilt
    // camera from a recording: the engine drives the simulated base and grabs the recording.
    const fs::path dir = tmp_.path().toStdString();
    fixture::writeFolder(dir / "rec", 20);
    const auto cam = fixture::settings(dir / "rec", fixture::writeCalibration(dir), {{"fps", 10}});
    const std::string sim = nlohmann::json{{"world", worldFile()}, {"render", false}}.dump();
    std::vector<engine::DeviceSet::Part> parts;
    parts.push_back({"devices[0] (opencv-camera)", plugin("opencv-camera", cam),
                     std::vector<std::string>{"camera:pantilt"}});
    parts.push_back({"devices[1] (sim-osg)", plugin("sim-osg", sim),
                     std::vector<std::string>{"base", "pantilt"}});
    auto devices = engine::DeviceSet::fromParts(std::move(parts));
    QVERIFY(devices.base && devices.panTilt);
    QCOMPARE(devices.cameras.size(), std::size_t(1));
    QVERIFY(devices.simulation);  // the simulator drives the base: ground truth for telemetry
    engine::EngineConfig cfg;
    cfg.stopAfter = 1s;
    engine::Engine eng(cfg, std::make_shared<hardware::SimulatedClock>(), std::move(devices));
    eng.addTask("teleop", 0ns, [&eng](const engine::CycleContext&) {
      eng.post(engine::TeleopTwist{{0.2, 0.0}});
    });
    eng.start();
    eng.waitUntilStopped();
    const auto t = eng.telemetry();
    QVERIFY2(!t->safeStop, t->stopReason.c_str());
    QCOMPARE(t->frames.size(), std::size_t(1));
    QCOMPARE(fixture::indexOf(t->frames[0].frame.image), 9);  // ~1 s at 10 fps
    QVERIFY(t->odometry.pose.z > 0.1);                        // the base drove
  }

  void missingOrDoubleRolesAreRefused() {
    const fs::path dir = tmp_.path().toStdString();
    fixture::writeFolder(dir / "rec2", 3);
    const auto cam = fixture::settings(dir / "rec2", fixture::writeCalibration(dir));
    const std::string sim = nlohmann::json{{"world", worldFile()}, {"render", false}}.dump();
    {
      std::vector<engine::DeviceSet::Part> parts;
      parts.push_back({"devices[0] (opencv-camera)", plugin("opencv-camera", cam),
                       std::vector<std::string>{"base"}});
      try {
        engine::DeviceSet::fromParts(std::move(parts));
        QFAIL("a camera plugin accepted as the base");
      } catch (const hardware::ProfileError& e) {
        QVERIFY2(QString(e.what()).contains(
                     "devices[0] (opencv-camera): does not offer base (it offers camera:pantilt)"),
                 e.what());
      }
    }
    {
      // Both offer the pan-tilt camera role when sim-osg renders; without "provides" that clashes.
      const std::string renderSim =
          nlohmann::json{{"world", worldFile()}, {"render", false}}.dump();
      std::vector<engine::DeviceSet::Part> parts;
      parts.push_back({"a (sim-osg)", plugin("sim-osg", renderSim), std::nullopt});
      parts.push_back({"b (sim-osg)", plugin("sim-osg", sim), std::nullopt});
      try {
        engine::DeviceSet::fromParts(std::move(parts));
        QFAIL("two bases accepted");
      } catch (const hardware::ProfileError& e) {
        QVERIFY2(QString(e.what()).contains("b (sim-osg): base is also offered by a (sim-osg)"),
                 e.what());
      }
    }
  }
};

QTEST_APPLESS_MAIN(TestHardwareProfile)
#include "test_hardware_profile.moc"
