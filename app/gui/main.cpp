// visnav: the operator window. Opens the default (or given) world in the simulator on the wall
// clock (or a hardware profile's devices), the operator database, and the main window; File >
// Connect to hardware… switches the running session to a profile's devices. Anything that cannot be
// opened is shown in a message box naming the file and the problem, and the exit code is non-zero.

#include <QApplication>
#include <QDockWidget>
#include <QMessageBox>
#include <QSettings>
#include <QStandardPaths>
#include <QTimer>
#include <cstdio>
#include <exception>
#include <functional>
#include <memory>
#include <optional>

#include "app_paths.h"
#include "connection_dialog.h"
#include "corridor_replay_run.h"
#include "engine_bridge.h"
#include "gui_options.h"
#include "main_window.h"
#include "mission_behaviours.h"
#include "mission_host.h"
#include "osg_render_service.h"
#include "profile_session.h"
#include "recording_control.h"
#include "replay_panel.h"
#include "servo_panel.h"
#include "session.h"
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

/// A session opened and not yet shown: its engine (not started) and what the window needs.
struct OpenedSession {
  std::unique_ptr<engine::Engine> engine;
  std::shared_ptr<app::PerceptionControl> perception;
  std::shared_ptr<teach::TeachSession> teach;
  std::shared_ptr<sim::RenderBackend> renderer;
  std::shared_ptr<recording::RecordingSwitch> recordSwitch;
  ui::SessionInfo info;
};

OpenedSession openSimulator(const std::filesystem::path& world, std::uint64_t seed,
                            const std::filesystem::path& db) {
  app::SimSessionOptions so;
  so.world = world;
  so.seed = seed;
  so.realtime = true;     // the operator drives against the wall clock
  so.teachDatabase = db;  // teach mode writes the operator database (own connection)
  auto session = app::openSimSession(so);
  OpenedSession o{std::move(session.engine), session.perception,   session.teach,
                  session.renderer,          session.recordSwitch, {}};
  o.info.worldFile = QString::fromStdString(world.string());
  o.info.pluginFile = QString::fromStdString(session.pluginFile);
  o.info.renderPlatform = QString::fromStdString(session.renderPlatform);
  o.info.simulated = true;
  return o;
}

/// Real (or mixed) hardware: the devices the profile names, on the wall clock.
OpenedSession openProfile(hardware::HardwareProfile profile, const std::string& origin,
                          const std::filesystem::path& db) {
  auto ps = app::openProfileSession(std::move(profile), origin, {}, db);
  OpenedSession o{std::move(ps.engine), ps.perception, ps.teach, nullptr, ps.recordSwitch, {}};
  o.info.worldFile = QObject::tr("hardware profile %1").arg(QString::fromStdString(origin));
  o.info.pluginFile = QString::fromStdString(ps.profile.name);
  o.info.simulated = false;
  return o;
}

/// A running session: the engine behind its bridge and the window on it.
struct RunningSession {
  std::shared_ptr<app::MissionHost> missionHost;
  std::unique_ptr<ui::EngineBridge> bridge;
  std::shared_ptr<sim::RenderBackend> renderer;
  std::unique_ptr<ui::MainWindow> window;
  ~RunningSession() {
    window.reset();    // its 3D view's render thread goes before the renderer
    renderer.reset();  // before the engine, whose provider may be the renderer's plugin
    bridge.reset();    // stops the engine: zero to every actuator
  }
};

std::unique_ptr<RunningSession> startSession(OpenedSession o, QSettings& settings,
                                             store::Database& database) {
  auto r = std::make_unique<RunningSession>();
  // Missions: one engine task, the map chosen later in the mission console (mission_host.h).
  r->missionHost = std::make_shared<app::MissionHost>(*o.engine);
  app::MissionHost::addTask(r->missionHost, *o.engine);
  // The behaviours of core/navigation on this world; perception runs while a map is installed
  // for missions (the homing layers hand it their reference views).
  r->missionHost->setRegistrationSource(
      [world = std::filesystem::path(o.info.worldFile.toStdString()), perception = o.perception](
          const std::filesystem::path& db, std::int64_t mapId) {
        perception->require("mission", true);
        return app::missionBehaviours(app::missionBehaviourContext(world, db, mapId, perception));
      });
  r->bridge = std::make_unique<ui::EngineBridge>(std::move(o.engine));
  r->bridge->setPerception(o.perception);
  r->bridge->setTeachSession(o.teach);
  r->bridge->setMissionHost(r->missionHost);
  r->renderer = o.renderer;
  r->window = std::make_unique<ui::MainWindow>(*r->bridge, o.renderer, o.info, settings);
  // the servo panel renders its poster scenes with its own sim-osg render service
  r->window->servoPanel()->setEnvironment(
      [](const sim::World& w) {
        return std::shared_ptr<sim::RenderBackend>(simosg::createOsgRenderService(w));
      },
      &database);
  r->window->replayPanel()->setRunFactory(app::corridorReplayRuns());
  // Record (Ctrl+R): sub-folders of <data dir>/recordings, e.g. ~/.local/share/VisNav/visnav
  r->window->setRecordingSwitch(
      o.recordSwitch,
      std::filesystem::path(
          QStandardPaths::writableLocation(QStandardPaths::AppDataLocation).toStdString()) /
          "recordings");
  r->window->show();
  r->window->warmUpRendering();  // before the engine's camera grabs share the render thread
  r->bridge->start();
  return r;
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
  std::unique_ptr<RunningSession> running;
  std::optional<OpenedSession> pending;  // opened by the connection dialog, not yet running
  const std::vector<std::filesystem::path> profileFolders{ui::userProfileFolder(),
                                                          app::resourceDir() / "profiles"};
  std::vector<std::string> plugins;
  for (const auto& p : hardware::PluginRegistry::withDefaultPath().discover())
    plugins.push_back(p.name);

  std::function<void()> startRunning;
  auto openDialog = [&] {
    ui::ConnectionDialog dialog(
        profileFolders, ui::userProfileFolder(), plugins,
        [&](const hardware::HardwareProfile& profile, const QString& origin) -> QString {
          try {
            pending = openProfile(profile, origin.toStdString(), dbPath);
            return {};
          } catch (const std::exception& e) {
            return QString::fromUtf8(e.what());
          }
        },
        running->window.get());
    dialog.exec();
    // Switch after the dialog and the action that opened it have returned (the window goes).
    if (pending) QTimer::singleShot(0, qApp, [&] { startRunning(); });
  };
  startRunning = [&] {
    running.reset();  // the old window, renderer and engine (its actuators at zero) go first
    pending->info.databasePath = QString::fromStdString(database->path().string());
    running = startSession(std::move(*pending), settings, *database);
    pending.reset();
    running->window->setConnectHandler(openDialog);
  };

  try {
    if (!options->profile.isEmpty()) {
      const std::filesystem::path profile = options->profile.toStdString();
      try {
        pending = openProfile(hardware::loadHardwareProfile(profile), profile.string(), dbPath);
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
        pending = openSimulator(world, options->seed, dbPath);
      } catch (const std::exception& e) {
        return fail(QObject::tr("Cannot start the simulator"),
                    QObject::tr("The simulator could not be started with the world %1:\n\n%2")
                        .arg(QString::fromStdString(world.string()), QString::fromUtf8(e.what())));
      }
    }
    startRunning();
  } catch (const std::exception& e) {
    return fail(QObject::tr("Cannot start"), QString::fromUtf8(e.what()));
  }

  auto& window = *running->window;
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
  if (options->missionGoal > 0 && window.missionPanel()) {
    servoDock = window.dock("missionDock");  // grabbed alone like the servo panel
    servoDock->raise();
    if (!options->screenshot.isEmpty()) {
      servoDock->setFloating(true);
      servoDock->resize(900, 1000);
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
        replay->setGainsB(options->replayLateralGain, replay->runA()->headingGain());
      replay->play();
    }
  }
  if (options->connectDialog) {
    // Shown at once (the window goes on behind it); with --screenshot the dialog is grabbed.
    QTimer::singleShot(500, &window, [&] { openDialog(); });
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
  running.reset();  // the window (and its 3D view render thread), the renderer, then the engine
  return code;
}
