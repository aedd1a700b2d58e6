// File > Connect to hardware… end to end (issue 9, docs/hardware.md), through the operator
// window's sessions (app/gui/operator_sessions.h): the window's action opens the connection
// dialog; a profile whose device cannot be opened is refused there with the reason, and the
// running session goes on; a rosbridge profile (the fake robot, the real protocol and plugin)
// replaces the simulator session and gets the operator's commands; switching away from it
// closes the connection with a zero twist as the robot's last command.

#include <QAction>
#include <QApplication>
#include <QPlainTextEdit>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <chrono>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "connection_dialog.h"
#include "engine_bridge.h"
#include "main_window.h"
#include "operator_sessions.h"
#include "operator_status_bar.h"
#include "rosbridge_rig.h"
#include "visnav/hardware/plugin_registry.h"
#include "visnav/store/database.h"
#include "visnav_build_paths.h"

using namespace visnav;
namespace fs = std::filesystem;

namespace {

const fs::path kShipped = visnav::build_paths::sourcePath("/resources/profiles");

/// The shipped simulator profile without rendering (fast, no GL).
QString simulatorText(const QString& world = "worlds/default.json") {
  std::ifstream in(kShipped / "simulator.json");
  std::stringstream s;
  s << in.rdbuf();
  return QString::fromStdString(s.str())
      .replace("\"render\": true", "\"render\": false")
      .replace("worlds/default.json", world);
}

std::vector<std::string> installedPlugins() {
  std::vector<std::string> names;
  for (const auto& p : hardware::PluginRegistry::withDefaultPath().discover())
    names.push_back(p.name);
  return names;
}

/// The fake robot as a hardware profile: base, pan-tilt and camera over rosbridge. Silence
/// limits generous for a loaded machine (the watchdog has its own tests).
QString robotProfile(const rosbridge::FakeRosbridgeRobot& robot, const rosbridge::RigOptions& o) {
  nlohmann::json profile{
      {"name", "fake-robot"},
      {"devices",
       {{{"plugin", "rosbridge"},
         {"settings", nlohmann::json::parse(rosbridge::RosbridgeRig::settingsJson(robot.url(), o))},
         {"provides", {"base", "pantilt", "camera:pantilt"}}}}}};
  return QString::fromStdString(profile.dump(2));
}

std::uint64_t cycleOf(const app::OperatorSessions& s) {
  const auto t = s.bridge() ? s.bridge()->latest() : nullptr;
  return t ? t->cycle : 0;
}

}  // namespace

class TestSessionSwitch : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  fs::path dir() const { return fs::path(tmp_.path().toStdString()); }

  /// Triggers the window's File > Connect to hardware…, runs `fill` on the dialog it shows
  /// (modal), and returns once the dialog has closed (rejected if `fill` left it open). False
  /// when no dialog came up.
  static bool throughDialog(app::OperatorSessions& s,
                            const std::function<void(ui::ConnectionDialog&)>& fill) {
    bool seen = false;
    QTimer poll;
    poll.setInterval(20);
    QObject::connect(&poll, &QTimer::timeout, [&] {
      auto* d = qobject_cast<ui::ConnectionDialog*>(QApplication::activeModalWidget());
      if (!d || seen) return;
      seen = true;
      poll.stop();
      fill(*d);
      if (d->isVisible()) d->reject();
    });
    poll.start();
    s.window()->connectAction()->trigger();  // the dialog's event loop runs in here
    return seen;
  }

 private slots:
  void connectionDialogSwitchesTheSession() {
    auto db = store::Database::open(dir() / "operator.db");
    QSettings settings(QString::fromStdString((dir() / "ui.ini").string()), QSettings::IniFormat);
    app::OperatorSessions sessions(settings, db,
                                   {{dir() / "profiles", kShipped},
                                    dir() / "profiles",
                                    installedPlugins(),
                                    dir() / "recordings"});
    sessions.start(app::openProfile(
        hardware::resolveHardwareProfile(simulatorText().toStdString(), kShipped / "sim.json"),
        "sim.json", db.path()));
    QCOMPARE(sessions.sessionsStarted(), 1);
    auto* first = sessions.window();
    QVERIFY(first->connectAction()->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(cycleOf(sessions) > 5, 5000);

    // 1. A profile whose device cannot be opened: the reason in the dialog, the session stays.
    QString refused;
    QVERIFY(throughDialog(sessions, [&](ui::ConnectionDialog& d) {
      QVERIFY(d.selectProfile(kShipped / "simulator.json"));
      d.editor()->setPlainText(simulatorText("worlds/no-such-world.json"));
      if (!d.connectProfile()) refused = d.connectionError();
    }));
    QVERIFY2(refused.contains("no-such-world.json"), qPrintable(refused));
    QVERIFY2(refused.contains("devices[0] (sim-osg)"), qPrintable(refused));
    QTest::qWait(200);  // no switch is pending
    QCOMPARE(sessions.sessionsStarted(), 1);
    QCOMPARE(sessions.window(), first);
    const auto cycles = cycleOf(sessions);
    QTRY_VERIFY_WITH_TIMEOUT(cycleOf(sessions) > cycles + 5, 3000);  // the engine runs on

    // 2. The fake robot's profile: the session switches to it, and the operator drives it.
    rosbridge::RigOptions o;
    o.robot.cmdTimeoutS = 60;  // only a zero twist from VisNav stops it within this test
    o.silenceMs = 1000;
    o.panTiltSilenceMs = 1000;
    o.calibration = dir() / "camera.yaml";
    std::ofstream(o.calibration)
        << "image_width: 320\nimage_height: 240\ncamera_name: fake\ncamera_matrix:\n  rows: 3\n"
           "  cols: 3\n  data: [300, 0, 160, 0, 300, 120, 0, 0, 1]\ndistortion_model: plumb_bob\n"
           "distortion_coefficients:\n  rows: 1\n  cols: 5\n  data: [0, 0, 0, 0, 0]\n";
    rosbridge::FakeRosbridgeRobot robot(o.robot);
    bool connected = false;
    QVERIFY(throughDialog(sessions, [&](ui::ConnectionDialog& d) {
      d.editor()->setPlainText(robotProfile(robot, o));
      connected = d.connectProfile();
      if (!connected) qWarning("%s", qPrintable(d.connectionError() + d.validationError()));
    }));
    QVERIFY(connected);
    QTRY_COMPARE_WITH_TIMEOUT(sessions.sessionsStarted(), 2, 3000);
    QTRY_COMPARE_WITH_TIMEOUT(robot.openConnections(), 1, 3000);
    auto* bar = sessions.window()->operatorStatusBar();
    QTRY_VERIFY_WITH_TIMEOUT(bar->deviceOk().count("base") && bar->deviceOk().at("base"), 5000);
    sessions.bridge()->holdTwist(ui::TwistSource::Keyboard, {0.2, 0.0});
    const auto stopReason = [&] {
      const auto t = sessions.bridge()->latest();
      return t ? QString::fromStdString(t->stopReason) : QString("no telemetry");
    };
    QTRY_VERIFY2_WITH_TIMEOUT(robot.commanded().v > 0.1, qPrintable(stopReason()), 5000);
    QTRY_VERIFY_WITH_TIMEOUT(std::hypot(robot.pose().x, robot.pose().z) > 0.05, 5000);
    qInfo("the fake robot: %zu commands, moved %.2f m under the keys", robot.commandsReceived(),
          std::hypot(robot.pose().x, robot.pose().z));

    // 3. Away again, to the simulator: the robot's last command is zero, its connection closed.
    const auto switched = std::chrono::steady_clock::now();
    QVERIFY(throughDialog(sessions, [&](ui::ConnectionDialog& d) {
      QVERIFY(d.selectProfile(kShipped / "simulator.json"));
      d.editor()->setPlainText(simulatorText());
      connected = d.connectProfile();
    }));
    QVERIFY(connected);
    QTRY_COMPARE_WITH_TIMEOUT(sessions.sessionsStarted(), 3, 3000);
    QTRY_COMPARE_WITH_TIMEOUT(robot.openConnections(), 0, 3000);
    QVERIFY(robot.zeroCommandSince(switched).has_value());
    QCOMPARE(robot.commanded().v, 0.0);
    QCOMPARE(robot.commanded().omega, 0.0);
    const auto received = robot.commandsReceived();
    QTest::qWait(300);
    QCOMPARE(robot.commandsReceived(), received);           // nothing drives it any more
    QTRY_VERIFY_WITH_TIMEOUT(cycleOf(sessions) > 5, 5000);  // the new simulator session runs
    qInfo("refused: %s", qPrintable(refused));
  }
};

QTEST_MAIN(TestSessionSwitch)
#include "test_session_switch.moc"
