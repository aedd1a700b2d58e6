// The connection dialog, the status bar and the Record action on a hardware profile (issue 9,
// docs/hardware.md, docs/recording.md): profiles listed from the user's folder and the shipped
// ones, a bad field refused with a message naming it, "Save as" writing a profile that loads,
// a failed connection leaving the dialog open with the reason, a profile session's devices in
// the status bar with their rate and latency, and a recording started and stopped while the
// engine runs that reads back complete.

#include <QAction>
#include <QDockWidget>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSettings>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QtTest>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "connection_dialog.h"
#include "engine_bridge.h"
#include "main_window.h"
#include "operator_status_bar.h"
#include "profile_session.h"
#include "recording_control.h"
#include "visnav/hardware/plugin_registry.h"
#include "visnav/recording/recording.h"
#include "visnav_build_paths.h"

using namespace visnav;
namespace fs = std::filesystem;

namespace {

const fs::path kShipped = visnav::build_paths::sourcePath("/resources/profiles");

/// The shipped simulator profile without rendering (fast, no GL).
QString simulatorText(bool render = false) {
  std::ifstream in(kShipped / "simulator.json");
  std::stringstream s;
  s << in.rdbuf();
  QString t = QString::fromStdString(s.str());
  if (!render) t.replace("\"render\": true", "\"render\": false");
  return t;
}

std::vector<std::string> installedPlugins() {
  std::vector<std::string> names;
  for (const auto& p : hardware::PluginRegistry::withDefaultPath().discover())
    names.push_back(p.name);
  return names;
}

}  // namespace

class TestHardwareUi : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  fs::path userDir_;

  std::unique_ptr<ui::ConnectionDialog> dialog(ui::ConnectionDialog::Connector c = {}) {
    return std::make_unique<ui::ConnectionDialog>(std::vector<fs::path>{userDir_, kShipped},
                                                  userDir_, installedPlugins(), std::move(c));
  }

 private slots:
  void initTestCase() { userDir_ = fs::path(tmp_.path().toStdString()) / "profiles"; }

  void listsProfilesAndValidatesFields() {
    auto d = dialog();
    QCOMPARE(d->profileList()->count(), 3);  // the shipped ones; the user folder is empty
    QVERIFY(d->selectProfile(kShipped / "simulator.json"));
    QVERIFY2(d->validationError().isEmpty(), qPrintable(d->validationError()));
    QVERIFY(d->connectButton()->isEnabled());
    QCOMPARE(d->deviceTree()->topLevelItemCount(), 1);
    auto* sim = d->deviceTree()->topLevelItem(0);
    QCOMPARE(sim->text(0), QString("sim-osg"));
    // the settings with ${profile_dir} resolved to the profile's folder
    bool world = false;
    for (int i = 0; i < sim->childCount(); ++i)
      if (sim->child(i)->text(0) == "world") {
        world = true;
        QVERIFY(fs::exists(sim->child(i)->text(1).toStdString()));
      }
    QVERIFY(world);

    // A bad field: the message names it; Connect and Save as are off.
    QString text = simulatorText();
    d->editor()->setPlainText(QString(text).replace("\"plugin\": \"sim-osg\"", "\"plugin\": 5"));
    QVERIFY2(d->validationError().contains("devices[0].plugin"), qPrintable(d->validationError()));
    QVERIFY(!d->connectButton()->isEnabled());
    QVERIFY(!d->saveAsButton()->isEnabled());
    d->editor()->setPlainText(QString(text).replace("\"sim-osg\"", "\"sim-osgx\""));
    QVERIFY2(d->validationError().contains("devices[0].plugin: no plugin \"sim-osgx\""),
             qPrintable(d->validationError()));
    d->editor()->setPlainText(
        QString(text).replace("\"render\": false}", "\"render\": false}, \"provides\": [\"arm\"]"));
    QVERIFY2(d->validationError().contains("devices[0].provides[0]"),
             qPrintable(d->validationError()));
    d->editor()->setPlainText(text.left(text.size() / 2));  // cut short
    QVERIFY(!d->validationError().isEmpty());
    QVERIFY(!d->connectButton()->isEnabled());
    // Negative control: the valid text is accepted again.
    d->editor()->setPlainText(text);
    QVERIFY2(d->validationError().isEmpty(), qPrintable(d->validationError()));
    QVERIFY(d->connectButton()->isEnabled());
  }

  void savesANewProfile() {
    auto d = dialog();
    QVERIFY(d->selectProfile(kShipped / "simulator.json"));
    d->editor()->setPlainText(simulatorText());
    QString error;
    const auto file = d->saveAs("lab-copy", error);
    QVERIFY2(file, qPrintable(error));
    QCOMPARE(file->parent_path(), userDir_);
    QCOMPARE(d->profileList()->count(), 4);
    // It loads from its new folder: the world the shipped profile named is still found.
    const auto p = hardware::loadHardwareProfile(*file);
    QCOMPARE(p.name, std::string("lab-copy"));
    const auto settings = nlohmann::json::parse(p.devices.at(0).settingsJson);
    QVERIFY(fs::exists(settings.at("world").get<std::string>()));
    QCOMPARE(settings.at("render").get<bool>(), false);
    // Refused: the same name again, and a name that is not a file name.
    QVERIFY(!d->saveAs("lab-copy", error));
    QVERIFY2(error.contains("already exists"), qPrintable(error));
    QVERIFY(!d->saveAs("../escape", error));
    QCOMPARE(d->profileList()->count(), 4);
  }

  void failedConnectionKeepsTheDialog() {
    int calls = 0;
    auto d = dialog([&](const hardware::HardwareProfile& profile, const QString& origin) {
      ++calls;
      try {
        app::openProfileSession(profile, origin.toStdString(), {});
        return QString();
      } catch (const std::exception& e) {
        return QString::fromUtf8(e.what());
      }
    });
    QVERIFY(d->selectProfile(kShipped / "simulator.json"));
    d->editor()->setPlainText(
        simulatorText().replace("worlds/default.json", "worlds/no-such-world.json"));
    QVERIFY(d->validationError().isEmpty());  // valid as a profile; the plugin refuses it
    QVERIFY(!d->connectProfile());
    QCOMPARE(calls, 1);
    QVERIFY2(d->connectionError().contains("no-such-world.json"), qPrintable(d->connectionError()));
    QVERIFY2(d->connectionError().contains("devices[0] (sim-osg)"),
             qPrintable(d->connectionError()));
    QVERIFY(d->result() != QDialog::Accepted);
    // Negative control: the good profile connects and the dialog closes accepted.
    d->editor()->setPlainText(simulatorText());
    QVERIFY2(d->connectProfile(), qPrintable(d->connectionError()));
    QCOMPARE(d->result(), int(QDialog::Accepted));
  }

  void profileSessionInTheWindow() {
    // Rendered cameras on a shared, loaded machine (llvmpipe): generous device deadlines, so a
    // slow frame is no fault here (the watchdog has its own tests).
    engine::EngineConfig config;
    config.deviceDeadline = std::chrono::seconds(5);
    config.cameraSilence = std::chrono::seconds(0);
    config.overrunFactor = 100.0;
    auto ps = app::openProfileSession(
        hardware::resolveHardwareProfile(simulatorText(true).toStdString(), kShipped / "sim.json"),
        "sim.json", config);
    QCOMPARE(ps.roles.size(), std::size_t(4));
    auto recordSwitch = ps.recordSwitch;
    ui::EngineBridge bridge(std::move(ps.engine));
    bridge.setPerception(ps.perception);
    QSettings settings(
        QString::fromStdString((fs::path(tmp_.path().toStdString()) / "ui.ini").string()),
        QSettings::IniFormat);
    ui::SessionInfo info;
    info.simulated = false;
    auto window = std::make_unique<ui::MainWindow>(bridge, nullptr, info, settings);
    const fs::path recordings = fs::path(tmp_.path().toStdString()) / "recordings";
    window->setRecordingSwitch(recordSwitch, recordings);
    window->show();
    bridge.start();

    // The status bar: one badge per device, ok, with its call rate and last-call latency.
    auto* bar = window->operatorStatusBar();
    QTRY_COMPARE_WITH_TIMEOUT(bar->deviceOk().size(), std::size_t(4), 3000);
    QTRY_VERIFY_WITH_TIMEOUT(bar->deviceRateHz("base") > 0, 4000);
    for (const auto& [name, ok] : bar->deviceOk()) {
      QVERIFY2(ok, qPrintable(name + ": " + QString::fromStdString(bridge.latest()->stopReason)));
      QVERIFY2(bar->deviceText(name).contains(" Hz · ") && bar->deviceText(name).endsWith(" ms"),
               qPrintable(bar->deviceText(name)));
    }
    // The base gets two calls per engine cycle (an odometry read and a command): its rate is
    // twice the engine's (measured over the last second by the engine; the machine may be
    // loaded, so not the nominal 30 Hz).
    const double engineHz = bridge.latest()->rateHz;
    qInfo("base %.1f Hz, engine %.1f Hz (nominal %.1f Hz): %s", bar->deviceRateHz("base"), engineHz,
          bridge.nominalRateHz(), qPrintable(bar->deviceText("base")));
    QVERIFY(std::abs(bar->deviceRateHz("base") - 2 * engineHz) < 0.3 * 2 * engineHz);
    // Every readout and badge shows its whole text (a bold, padded badge measured on plain
    // text was clipped: "ngine 19.1 Hz · 48.5 m").
    QApplication::processEvents();
    for (auto* label : bar->findChildren<QLabel*>()) {
      if (!label->isVisible() || label->text().isEmpty()) continue;
      QVERIFY2(label->width() >= label->sizeHint().width(),
               qPrintable(QString("'%1' is %2 px wide, needs %3 px (window %4 px)")
                              .arg(label->text())
                              .arg(label->width())
                              .arg(label->sizeHint().width())
                              .arg(window->width())));
    }

    // Record while the engine runs; the readout shows the size and frames of the recording.
    auto* rc = window->recordingControl();
    QVERIFY(rc);
    QVERIFY(window->menuBar()->actions().at(0)->menu()->actions().contains(rc->action()));
    QVERIFY2(rc->start(), qPrintable(rc->lastError()));
    QVERIFY(rc->action()->isChecked());
    QTest::qWait(2000);
    const auto status = recordSwitch->recorder()->status();
    rc->refresh();
    const QString readout = rc->readout()->text();
    qInfo("while recording: %s", qPrintable(readout));
    QVERIFY(status.framesWritten > 5);
    const double shownMb = readout.section(' ', 2, 2).toDouble();
    QVERIFY2(std::abs(shownMb - double(status.bytes) / 1e6) < 0.5, qPrintable(readout));
    QVERIFY(shownMb > 0.1);
    QVERIFY2(readout.contains(" frames"), qPrintable(readout));
    const auto folder = rc->folder();
    rc->stop();
    QVERIFY(!rc->recording());
    QVERIFY(!rc->action()->isChecked());
    const auto rec = recording::Recording::open(folder);
    QVERIFY(rec->complete());
    QVERIFY(rec->frameCount() >= status.framesWritten);
    qInfo("recorded %zu odometry samples, %zu frames, %zu twists in %.2f s", rec->odometry().size(),
          rec->frameCount(), rec->twists().size(), hardware::toSeconds(rec->end() - rec->start()));
    // one odometry read and one command per engine cycle (the engine's rate depends on the load)
    QVERIFY(rec->odometry().size() > 5);
    QVERIFY(std::abs(double(rec->odometry().size()) - double(rec->twists().size())) <= 1);
    QCOMPARE(rec->manifest().cameras.size(), std::size_t(2));
    QVERIFY(!rec->manifest().simulatedClock);  // a profile session runs on the wall clock
    // Negative control: a folder that is not empty is refused with the reason; nothing records.
    QVERIFY(!rc->start(folder));
    QVERIFY2(rc->lastError().contains("not empty"), qPrintable(rc->lastError()));
    QVERIFY(!rc->recording());

    // The replay dock is a panel like the others: its place is saved with the layout.
    auto* replayDock = window->dock("replayDock");
    QVERIFY(replayDock);
    window->addDockWidget(Qt::RightDockWidgetArea, replayDock);
    replayDock->show();
    window->close();  // saves the layout
    window.reset();
    auto again = std::make_unique<ui::MainWindow>(bridge, nullptr, info, settings);
    again->show();
    QCOMPARE(again->dockWidgetArea(again->dock("replayDock")), Qt::RightDockWidgetArea);
    QVERIFY(again->dock("replayDock")->isVisible());
  }
};

QTEST_MAIN(TestHardwareUi)
#include "test_hardware_ui.moc"
