// visnav: the operator window. Opens the default (or given) world in the simulator on the wall
// clock (or a hardware profile's devices), the operator database, and the main window; File >
// Connect to hardware… switches the running session to a profile's devices. Anything that cannot be
// opened is shown in a message box naming the file and the problem, and the exit code is non-zero.

#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QMessageBox>
#include <QSettings>
#include <QStandardPaths>
#include <QTimer>
#include <cstdio>
#include <exception>
#include <optional>

#include "app_paths.h"
#include "gui_options.h"
#include "main_window.h"
#include "mission_panel.h"
#include "operator_sessions.h"
#include "profile_catalog.h"
#include "recording_control.h"
#include "replay_panel.h"
#include "servo_panel.h"
#include "viewgraph_panel.h"
#include "visnav/hardware/plugin_registry.h"
#include "visnav/store/database.h"

using namespace visnav;

namespace {

int fail(const QString& title, const QString& text) {
  std::fprintf(stderr, "visnav: %s: %s\n", qPrintable(title), qPrintable(text));
  QMessageBox box(QMessageBox::Critical, QObject::tr("VisNav — %1").arg(title), text);
  box.exec();
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("VisNav");
  QApplication::setApplicationName("visnav");
  QApplication::setApplicationDisplayName("VisNav");
  QApplication::setApplicationVersion(VISNAV_VERSION);

  QString error;
  const auto options = app::parseGuiOptions(QApplication::arguments(), error);
  if (!options) return fail(QObject::tr("Bad command line"), error);

  // The database first: refusing it must not leave a running engine behind.
  std::filesystem::path dbPath;
  std::optional<store::Database> database;
  try {
    dbPath = options->database.isEmpty() ? store::defaultDatabasePath()
                                         : std::filesystem::path(options->database.toStdString());
    database.emplace(store::Database::open(dbPath));
  } catch (const std::exception& e) {
    return fail(QObject::tr("Cannot open the database"),
                QObject::tr("The database %1 cannot be opened:\n\n%2\n\nChoose another file with "
                            "--database FILE.")
                    .arg(QString::fromStdString(dbPath.string()), QString::fromUtf8(e.what())));
  }

  // What runs: a simulator session, or a hardware profile's devices (File > Connect to
  // hardware… switches to another while the window is open).
  QSettings settings;  // ~/.config/VisNav/visnav.conf
  app::OperatorSessionsOptions so;
  so.profileFolders = {ui::userProfileFolder(), app::resourceDir() / "profiles"};
  so.saveFolder = ui::userProfileFolder();
  for (const auto& p : hardware::PluginRegistry::withDefaultPath().discover())
    so.plugins.push_back(p.name);
  // Record (Ctrl+R): sub-folders of <data dir>/recordings, e.g. ~/.local/share/VisNav/visnav
  so.recordingsFolder =
      std::filesystem::path(
          QStandardPaths::writableLocation(QStandardPaths::AppDataLocation).toStdString()) /
      "recordings";
  app::OperatorSessions sessions(settings, *database, std::move(so));
  std::optional<app::OpenedSession> opened;

  try {
    if (!options->profile.isEmpty()) {
      const std::filesystem::path profile = options->profile.toStdString();
      try {
        opened = app::openProfile(hardware::loadHardwareProfile(profile), profile.string(), dbPath);
      } catch (const std::exception& e) {
        return fail(
            QObject::tr("Cannot open the hardware"),
            QObject::tr("The hardware profile %1 could not be opened:\n\n%2")
                .arg(QString::fromStdString(profile.string()), QString::fromUtf8(e.what())));
      }
    } else {
      const std::filesystem::path world = options->world.isEmpty()
                                              ? app::defaultWorldFile()
                                              : std::filesystem::path(options->world.toStdString());
      try {
        opened = app::openSimulator(world, options->seed, dbPath);
      } catch (const std::exception& e) {
        return fail(QObject::tr("Cannot start the simulator"),
                    QObject::tr("The simulator could not be started with the world %1:\n\n%2")
                        .arg(QString::fromStdString(world.string()), QString::fromUtf8(e.what())));
      }
    }
    sessions.start(std::move(*opened));
  } catch (const std::exception& e) {
    return fail(QObject::tr("Cannot start"), QString::fromUtf8(e.what()));
  }

  auto& window = *sessions.window();
  QDockWidget* servoDock = nullptr;
  if (!options->servoScenario.isEmpty()) {
    servoDock = window.dock("servoDock");
    servoDock->raise();
    if (!options->screenshot.isEmpty()) {  // a large floating panel, grabbed alone
      servoDock->setFloating(true);
      servoDock->resize(1500, 900);
    }
    if (window.servoPanel()->loadScenarioFile(options->servoScenario)) window.servoPanel()->start();
  }
  if (!options->viewgraphScene.isEmpty()) {  // train the scene, then run; grabbed at the end
    auto* dock = window.dock("viewgraphDock");
    auto* panel = window.viewgraphPanel();
    panel->setStrategy(viewgraph::parseSwitchStrategy(options->viewgraphStrategy.toStdString()));
    panel->trainAndRun(options->viewgraphScene);
    dock->raise();
    if (!options->screenshot.isEmpty()) {
      dock->setFloating(true);
      dock->resize(1600, 1000);
    }
    if (!options->screenshot.isEmpty())
      QObject::connect(
          panel, &ui::ViewGraphPanel::runFinished, dock,
          [dock, file = options->screenshot, delayMs = int(options->screenshotDelayS * 1000)] {
            QTimer::singleShot(delayMs, dock, [dock, file] {
              QCoreApplication::exit(dock->grab().save(file, "PNG") ? 0 : 1);
            });
          },
          Qt::SingleShotConnection);
  }
  if (options->missionGoal > 0 && window.missionPanel()) {
    servoDock = window.dock("missionDock");  // grabbed alone like the servo panel
    servoDock->raise();
    if (!options->screenshot.isEmpty()) {
      servoDock->setFloating(true);
      servoDock->resize(900, 1000);
    }
    if (!options->missionAlign.isEmpty()) {
      auto* box = window.missionPanel()->alignWithBox();
      const int index = box->findData(options->missionAlign);
      if (index < 0) {
        QStringList known;
        for (int i = 1; i < box->count(); ++i) known << box->itemData(i).toString();
        std::fprintf(stderr, "visnav: --mission-align: the map has no product '%s' (known: %s)\n",
                     qPrintable(options->missionAlign),
                     known.isEmpty() ? "none" : qPrintable(known.join(", ")));
        return 2;
      }
      box->setCurrentIndex(index);
    }
    window.launchMission(options->missionGoal);
  }
  if (options->record && window.recordingControl() && !window.recordingControl()->start())
    std::fprintf(stderr, "visnav: %s\n", qPrintable(window.recordingControl()->lastError()));
  if (!options->replay.isEmpty()) {
    servoDock = window.dock("replayDock");  // grabbed alone like the servo panel
    servoDock->raise();
    if (!options->screenshot.isEmpty()) {
      servoDock->setFloating(true);
      servoDock->resize(1100, 800);
    }
    auto* replay = window.replayPanel();
    replay->setSpeed(0);  // lock-step
    if (replay->openRecording(options->replay.toStdString())) {
      if (options->replayLateralGain > 0)
        replay->setGainsB(options->replayLateralGain, replay->runA()->gain(1));
      replay->play();
    }
  }
  if (options->connectDialog) {
    // Shown at once (the window goes on behind it); with --screenshot the dialog is grabbed.
    QTimer::singleShot(500, &window, [&] { sessions.openDialog(); });
    if (!options->screenshot.isEmpty())
      QTimer::singleShot(static_cast<int>(options->screenshotDelayS * 1000), qApp,
                         [file = options->screenshot] {
                           for (auto* w : QApplication::topLevelWidgets())
                             if (w->objectName() == "connectionDialog" && w->isVisible()) {
                               QCoreApplication::exit(w->grab().save(file, "PNG") ? 0 : 1);
                               return;
                             }
                           QCoreApplication::exit(1);
                         });
  }
  if (options->connectDialog) {
    // the dialog's own screenshot above
  } else if (!options->viewgraphScene.isEmpty()) {
    // grabbed when the run has ended, above
  } else if (!options->screenshot.isEmpty() && servoDock) {
    QTimer::singleShot(static_cast<int>(options->screenshotDelayS * 1000), servoDock,
                       [servoDock, file = options->screenshot] {
                         const bool saved = servoDock->grab().save(file, "PNG");
                         QCoreApplication::exit(saved ? 0 : 1);
                       });
  } else if (!options->screenshot.isEmpty()) {
    window.scheduleScreenshot(options->screenshot,
                              static_cast<int>(options->screenshotDelayS * 1000));
  }
  const int code = QApplication::exec();
  return code;  // sessions goes: the window (its render thread), the renderer, then the engine
}
