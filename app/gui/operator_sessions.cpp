#include "operator_sessions.h"

#include <QCoreApplication>
#include <QSettings>
#include <QTimer>
#include <exception>

#include "connection_dialog.h"
#include "engine_bridge.h"
#include "main_window.h"
#include "mission_behaviours.h"
#include "mission_host.h"
#include "osg_render_service.h"
#include "profile_session.h"
#include "replay_panel.h"
#include "replay_runs.h"
#include "servo_panel.h"
#include "session.h"
#include "visnav/store/database.h"

namespace visnav::app {

OpenedSession::OpenedSession() = default;
OpenedSession::OpenedSession(OpenedSession&&) noexcept = default;
OpenedSession& OpenedSession::operator=(OpenedSession&&) noexcept = default;
OpenedSession::~OpenedSession() = default;

OpenedSession openSimulator(const std::filesystem::path& world, std::uint64_t seed,
                            const std::filesystem::path& db) {
  SimSessionOptions so;
  so.world = world;
  so.seed = seed;
  so.realtime = true;     // the operator drives against the wall clock
  so.teachDatabase = db;  // teach mode writes the operator database (own connection)
  auto session = openSimSession(so);
  OpenedSession o;
  o.engine = std::move(session.engine);
  o.perception = session.perception;
  o.teach = session.teach;
  o.renderer = session.renderer;
  o.recordSwitch = session.recordSwitch;
  o.info.worldFile = QString::fromStdString(world.string());
  o.info.pluginFile = QString::fromStdString(session.pluginFile);
  o.info.renderPlatform = QString::fromStdString(session.renderPlatform);
  o.info.simulated = true;
  return o;
}

OpenedSession openProfile(hardware::HardwareProfile profile, const std::string& origin,
                          const std::filesystem::path& db) {
  auto ps = openProfileSession(std::move(profile), origin, {}, db);
  OpenedSession o;
  o.engine = std::move(ps.engine);
  o.perception = ps.perception;
  o.teach = ps.teach;
  o.recordSwitch = ps.recordSwitch;
  o.info.worldFile = QCoreApplication::translate("visnav", "hardware profile %1")
                         .arg(QString::fromStdString(origin));
  o.info.pluginFile = QString::fromStdString(ps.profile.name);
  o.info.simulated = false;
  return o;
}

/// A running session: the engine behind its bridge and the window on it.
struct OperatorSessions::Running {
  std::shared_ptr<MissionHost> missionHost;
  std::unique_ptr<ui::EngineBridge> bridge;
  std::shared_ptr<sim::RenderBackend> renderer;
  std::unique_ptr<ui::MainWindow> window;
  ~Running() {
    window.reset();    // its 3D view's render thread goes before the renderer
    renderer.reset();  // before the engine, whose provider may be the renderer's plugin
    bridge.reset();    // stops the engine: zero to every actuator
  }
};

OperatorSessions::OperatorSessions(QSettings& settings, store::Database& database,
                                   OperatorSessionsOptions options)
    : settings_(settings), database_(database), options_(std::move(options)) {}

OperatorSessions::~OperatorSessions() = default;

ui::MainWindow* OperatorSessions::window() const {
  return running_ ? running_->window.get() : nullptr;
}

ui::EngineBridge* OperatorSessions::bridge() const {
  return running_ ? running_->bridge.get() : nullptr;
}

void OperatorSessions::start(OpenedSession o) {
  running_.reset();  // the old window, renderer and engine (its actuators at zero) go first
  o.info.databasePath = QString::fromStdString(database_.path().string());
  auto r = std::make_unique<Running>();
  // Missions: one engine task, the map chosen later in the mission console (mission_host.h).
  r->missionHost = std::make_shared<MissionHost>(*o.engine);
  MissionHost::addTask(r->missionHost, *o.engine);
  // The behaviours of core/navigation on this world; perception runs while a map is installed
  // for missions (the homing layers hand it their reference views).
  r->missionHost->setRegistrationSource(
      [world = std::filesystem::path(o.info.worldFile.toStdString()), perception = o.perception](
          const std::filesystem::path& db, std::int64_t mapId) {
        perception->require("mission", true);
        return missionBehaviours(missionBehaviourContext(world, db, mapId, perception));
      });
  r->bridge = std::make_unique<ui::EngineBridge>(std::move(o.engine));
  r->bridge->setPerception(o.perception);
  r->bridge->setTeachSession(o.teach);
  r->bridge->setMissionHost(r->missionHost);
  r->renderer = o.renderer;
  r->window = std::make_unique<ui::MainWindow>(*r->bridge, o.renderer, o.info, settings_);
  // the servo panel renders its poster scenes with its own sim-osg render service
  r->window->servoPanel()->setEnvironment(
      [](const sim::World& w) {
        return std::shared_ptr<sim::RenderBackend>(simosg::createOsgRenderService(w));
      },
      &database_);
  r->window->replayPanel()->setRunFactory(replayRuns());
  r->window->setRecordingSwitch(o.recordSwitch, options_.recordingsFolder);
  r->window->setConnectHandler([this] { openDialog(); });
  r->window->show();
  r->window->warmUpRendering();  // before the engine's camera grabs share the render thread
  r->bridge->start();
  running_ = std::move(r);
  ++started_;
}

QString OperatorSessions::connect(const hardware::HardwareProfile& profile, const QString& origin) {
  try {
    pending_ = openProfile(profile, origin.toStdString(), database_.path());
    return {};
  } catch (const std::exception& e) {
    return QString::fromUtf8(e.what());
  }
}

void OperatorSessions::openDialog() {
  {
    ui::ConnectionDialog dialog(
        options_.profileFolders, options_.saveFolder, options_.plugins,
        [this](const hardware::HardwareProfile& p, const QString& origin) {
          return connect(p, origin);
        },
        window());
    dialog.exec();
  }
  // Switch once the dialog and the action that opened it have returned: the window goes.
  if (pending_) QTimer::singleShot(0, &context_, [this] { switchToPending(); });
}

void OperatorSessions::switchToPending() {
  if (!pending_) return;
  auto opened = std::move(*pending_);
  pending_.reset();
  start(std::move(opened));
}

}  // namespace visnav::app
