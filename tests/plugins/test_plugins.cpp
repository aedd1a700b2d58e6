// Plugin registry and fault containment: a plugin with a wrong ABI, a factory that throws or
// fails, and devices that throw, block past their deadline or return NaN are each contained
// with a clear message and a safe stop — the engine keeps cycling and never crashes.

#include <QtTest>
#include <chrono>
#include <fstream>

#include "visnav/engine/engine.h"
#include "visnav/hardware/plugin_abi.h"
#include "visnav/hardware/plugin_registry.h"
#include "visnav_build_paths.h"

using namespace visnav;
using namespace std::chrono_literals;

namespace {

std::filesystem::path testPlugin(const std::string& mode) {
  return std::filesystem::path(visnav::build_paths::testPluginDir()) /
         ("libvisnav-plugin-fault-" + mode + ".so");
}

QString errorOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const hardware::PluginError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

// (moc cannot parse raw string literals inside a Q_OBJECT file, so JSON is built here.)
std::string simSettings(const std::string& world, bool render = false) {
  return "{\"world\": \"" + world + "\", \"render\": " + (render ? "true" : "false") + "}";
}

/// Runs `cycles` lock-step cycles on the plugin's devices with a held teleop command.
struct Run {
  engine::EngineReport report;
  std::shared_ptr<const engine::Telemetry> telemetry;
  double wallSeconds = 0;
};

Run runEngine(hardware::ProviderHandle provider, int cycles) {
  engine::EngineConfig cfg;
  cfg.stopAfter = cfg.period * cycles;
  cfg.deviceDeadline = 200ms;
  engine::Engine eng(cfg, std::make_shared<hardware::SimulatedClock>(),
                     engine::DeviceSet::fromProvider(std::move(provider)));
  eng.addTask("teleop", 0ns, [&eng](const engine::CycleContext&) {
    eng.post(engine::TeleopTwist{{0.3, 0.0}});
  });
  const auto t0 = std::chrono::steady_clock::now();
  eng.start();
  eng.waitUntilStopped();
  Run r;
  r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.report = eng.report();
  r.telemetry = eng.telemetry();
  return r;
}

}  // namespace

class TestPlugins : public QObject {
  Q_OBJECT

 private slots:
  void discoverListsManifestsAndSkipsWrongAbi() {
    hardware::PluginRegistry reg({visnav::build_paths::testPluginDir()});
    const auto found = reg.discover();
    QStringList names;
    for (const auto& p : found) names << QString::fromStdString(p.name);
    QVERIFY2(names.contains("fault-throws"), qPrintable(names.join(",")));
    QVERIFY(names.contains("fault-blocks"));
    QVERIFY(!names.contains("fault-wrong-abi"));
    bool reported = false;
    for (const auto& p : reg.problems())
      reported |= p.find("libvisnav-plugin-fault-wrong-abi.so") != std::string::npos &&
                  p.find("ABI version") != std::string::npos;
    QVERIFY(reported);
  }

  void wrongAbiIsRefusedNamingFileAndVersions() {
    const QString msg =
        errorOf([] { hardware::PluginRegistry::createFromFile(testPlugin("wrong-abi"), "{}"); });
    QVERIFY2(msg.contains("libvisnav-plugin-fault-wrong-abi.so"), qPrintable(msg));
    QVERIFY2(msg.contains(QString("ABI version %1").arg(VISNAV_PLUGIN_ABI_VERSION + 41)),
             qPrintable(msg));
    QVERIFY(msg.contains(QString::number(VISNAV_PLUGIN_ABI_VERSION)));
  }

  void factoryThrowsOrFailsWithMessage() {
    hardware::PluginRegistry reg({visnav::build_paths::testPluginDir()});
    QString msg = errorOf([&] { reg.create("fault-factory-throws", "{}"); });
    QVERIFY2(msg.contains("factory threw") && msg.contains("/dev/ttyUSB7"), qPrintable(msg));
    msg = errorOf([&] { reg.create("fault-factory-fails", "{}"); });
    QVERIFY2(msg.contains("settings.port: no such device"), qPrintable(msg));
  }

  void missingPluginAndNonPluginFiles() {
    hardware::PluginRegistry reg({visnav::build_paths::testPluginDir()});
    QString msg = errorOf([&] { reg.create("no-such-plugin", "{}"); });
    QVERIFY2(msg.contains("'no-such-plugin' not found") &&
                 msg.contains(visnav::build_paths::testPluginDir()),
             qPrintable(msg));
    QTemporaryDir dir;
    const auto bogus =
        std::filesystem::path(dir.path().toStdString()) / "libvisnav-plugin-bogus.so";
    { std::ofstream(bogus) << "not an ELF file"; }
    msg = errorOf([&] { hardware::PluginRegistry::createFromFile(bogus, "{}"); });
    QVERIFY2(msg.contains("libvisnav-plugin-bogus.so") && msg.contains("cannot be loaded"),
             qPrintable(msg));
  }

  void throwingDeviceLatchesSafeStop() {
    auto r = runEngine(hardware::PluginRegistry::createFromFile(testPlugin("throws"), "{}"), 30);
    QCOMPARE(r.report.cycles, std::uint64_t(30));  // kept cycling after the fault
    QVERIFY(r.telemetry->safeStop);
    const auto msg = QString::fromStdString(r.telemetry->stopReason);
    QVERIFY2(msg.contains("faulty-base") && msg.contains("readOdometry threw: encoder bus error"),
             qPrintable(msg));
    QCOMPARE(r.telemetry->devices.at(0).state, engine::DeviceState::Fault);
    QCOMPARE(r.telemetry->commandedTwist.v, 0.0);
  }

  void blockingDeviceMissesDeadlineWithoutFreezingEngine() {
    auto r = runEngine(hardware::PluginRegistry::createFromFile(testPlugin("blocks"), "{}"), 30);
    QCOMPARE(r.report.cycles, std::uint64_t(30));
    QVERIFY(r.telemetry->safeStop);
    const auto msg = QString::fromStdString(r.telemetry->stopReason);
    QVERIFY2(msg.contains("faulty-base: readOdometry missed its deadline of 200 ms"),
             qPrintable(msg));
    // One 200 ms deadline, not the plugin's 1.5 s block.
    QVERIFY2(r.wallSeconds < 1.0, qPrintable(QString::number(r.wallSeconds)));
  }

  void nonFiniteValueIsAFault() {
    auto r = runEngine(hardware::PluginRegistry::createFromFile(testPlugin("nan"), "{}"), 20);
    QVERIFY(r.telemetry->safeStop);
    QVERIFY2(QString::fromStdString(r.telemetry->stopReason).contains("non-finite"),
             qPrintable(QString::fromStdString(r.telemetry->stopReason)));
    QCOMPARE(r.telemetry->commandedTwist.v, 0.0);
  }

  void simPluginLoadsThroughRegistry() {
    hardware::PluginRegistry reg({visnav::build_paths::pluginDir()});
    const auto found = reg.discover();
    const auto sim =
        std::find_if(found.begin(), found.end(), [](const auto& p) { return p.name == "sim-osg"; });
    QVERIFY2(sim != found.end(), "sim-osg not found");
    const std::string settings = simSettings(std::string(visnav::build_paths::sourceDir()) +
                                             "/resources/worlds/default.json");
    auto provider = reg.create("sim-osg", settings);
    QVERIFY(provider->mobileBase());
    QVERIFY(provider->simulation());
    QVERIFY(provider->cameras().empty());
    const QString msg =
        errorOf([&] { reg.create("sim-osg", simSettings("/nonexistent/w.json", true)); });
    QVERIFY2(msg.contains("/nonexistent/w.json"), qPrintable(msg));
    const QString typo = errorOf([&] { reg.create("sim-osg", "{\"wrold\": \"x\"}"); });
    QVERIFY2(typo.contains("settings.wrold: unknown setting"), qPrintable(typo));
  }
};

QTEST_GUILESS_MAIN(TestPlugins)
#include "test_plugins.moc"
