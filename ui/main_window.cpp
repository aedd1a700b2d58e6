#include "main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QLabel>
#include <QMenuBar>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QWindow>

#include "camera_panel.h"
#include "engine_bridge.h"
#include "estop_banner.h"
#include "gamepad_input.h"
#include "gamepad_teleop.h"
#include "map_document.h"
#include "map_panel.h"
#include "map_view.h"
#include "mission_panel.h"
#include "operator_key_filter.h"
#include "operator_status_bar.h"
#include "perception_panel.h"
#include "recording_control.h"
#include "replay_panel.h"
#include "scene_view_3d.h"
#include "servo_panel.h"
#include "shortcut_sheet.h"
#include "status_colours.h"
#include "teach_panel.h"
#include "teleop_panel.h"
#include "themed_icon.h"
#include "viewgraph_panel.h"

// Resources of a static library are registered explicitly (outside any namespace).
static void initVisNavIcons() {
  Q_INIT_RESOURCE(icons);
}

namespace visnav::ui {

namespace {
const QString kMaxVKey = QStringLiteral("teleop/v1/maxV");
const QString kMaxOmegaKey = QStringLiteral("teleop/v1/maxOmegaDeg");
}  // namespace

MainWindow::MainWindow(EngineBridge& bridge, std::shared_ptr<sim::RenderBackend> renderer,
                       SessionInfo info, QSettings& settings, QWidget* parent)
    : QMainWindow(parent),
      bridge_(bridge),
      info_(std::move(info)),
      settings_(settings),
      layoutStore_(settings, kLayoutVersion) {
  initVisNavIcons();
  setObjectName("visnavMainWindow");
  setWindowTitle(info_.simulated ? tr("VisNav — simulator") : tr("VisNav"));
  setWindowIcon(QIcon(":/icons/visnav.svg"));
  setDockOptions(AnimatedDocks | AllowNestedDocks | AllowTabbedDocks);
  setCorner(Qt::TopRightCorner, Qt::RightDockWidgetArea);
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  setCorner(Qt::TopLeftCorner, Qt::LeftDockWidgetArea);
  setCorner(Qt::BottomLeftCorner, Qt::BottomDockWidgetArea);

  status_ = new OperatorStatusBar(this);
  status_->setEngineNominalRate(bridge_.nominalRateHz());
  setStatusBar(status_);
  buildToolBars();
  buildPanels(std::move(renderer));
  buildMenus();
  wireInput();

  connect(&bridge_, &EngineBridge::telemetryUpdated, this, &MainWindow::showTelemetry);
  restoreLayout();
  showTelemetry(bridge_.latest());
}

MainWindow::~MainWindow() {
  qApp->removeEventFilter(keyFilter_.get());
}

QAbstractButton* MainWindow::emergencyStopButton() const {
  return estop_;
}
QAbstractButton* MainWindow::resumeButton() const {
  return banner_->resumeButton();
}
bool MainWindow::stopBannerShown() const {
  return !bannerBar_->isHidden();
}

void MainWindow::setConnectHandler(std::function<void()> open) {
  connectHandler_ = std::move(open);
  connectAction_->setEnabled(connectHandler_ != nullptr);
}

void MainWindow::setRecordingSwitch(std::shared_ptr<recording::RecordingSwitch> recordSwitch,
                                    const std::filesystem::path& recordings) {
  if (recording_ || !recordSwitch) return;
  recording_ = new RecordingControl(std::move(recordSwitch), recordings, this);
  auto* action = recording_->action();
  action->setIcon(themedIcon(":/icons/record.svg"));
  fileMenu_->insertAction(fileMenu_->actions().value(1), action);
  operatorBar_->addSeparator();
  operatorBar_->addAction(action);
  if (auto* b = qobject_cast<QToolButton*>(operatorBar_->widgetForAction(action)))
    b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  operatorBar_->addWidget(recording_->readout());
  connect(recording_, &RecordingControl::message, this,
          [this](const QString& m) { status_->showMessage(m, 8000); });
}

void MainWindow::buildToolBars() {
  operatorBar_ = addToolBar(tr("Operator"));
  operatorBar_->setObjectName("operatorToolBar");
  operatorBar_->setMovable(false);
  operatorBar_->setFloatable(false);
  const int h = fontMetrics().height();
  operatorBar_->setIconSize(QSize(h * 3 / 2, h * 3 / 2));

  estop_ = new QToolButton(operatorBar_);
  estop_->setObjectName("emergencyStopButton");
  estop_->setText(tr("STOP"));
  estop_->setIcon(themedIcon(":/icons/estop.svg", true));
  estop_->setIconSize(QSize(h * 2, h * 2));
  estop_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  estop_->setToolTip(tr("Emergency stop (Space, works everywhere)"));
  estop_->setFocusPolicy(Qt::NoFocus);
  QFont f = estop_->font();
  f.setBold(true);
  f.setPointSizeF(f.pointSizeF() * 1.4);
  estop_->setFont(f);
  estop_->setMinimumHeight(h * 5 / 2);
  estop_->setMinimumWidth(h * 8);
  const QColor red = status::emergencyRed();
  estop_->setStyleSheet(
      QStringLiteral("QToolButton#emergencyStopButton { background-color: %1; "
                     "color: %2; border: 2px solid %3; border-radius: %4px; "
                     "padding: 2px %5px; }"
                     "QToolButton#emergencyStopButton:pressed { background-color: %3; }")
          .arg(red.name(), status::badgeText().name(), red.darker(150).name())
          .arg(h / 3)
          .arg(h / 2));
  connect(estop_, &QToolButton::clicked, &bridge_, &EngineBridge::emergencyStop);
  connect(estop_, &QToolButton::clicked, this, [this] {
    servo_->stop();
    viewgraph_->stop();
  });
  operatorBar_->addWidget(estop_);
  operatorBar_->addSeparator();

  auto* spacer = new QWidget(operatorBar_);
  spacer->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  operatorBar_->addWidget(spacer);
  if (info_.simulated) {
    auto* sim = new QLabel(tr("SIMULATOR"), operatorBar_);
    sim->setStyleSheet(status::badgeStyle(status::warning()));
    sim->setToolTip(tr("The robot and its cameras are simulated (sim-osg plugin)"));
    operatorBar_->addWidget(sim);
  }

  addToolBarBreak(Qt::TopToolBarArea);
  bannerBar_ = addToolBar(tr("Stop banner"));
  bannerBar_->setObjectName("stopBannerToolBar");
  bannerBar_->setMovable(false);
  bannerBar_->setFloatable(false);
  banner_ = new EStopBanner(bannerBar_);
  bannerBar_->addWidget(banner_);
  bannerBar_->hide();
  connect(banner_, &EStopBanner::resumeRequested, &bridge_, &EngineBridge::resume);
}

QDockWidget* MainWindow::addPanel(QWidget* panel, const QString& title, const QString& objectName,
                                  Qt::DockWidgetArea area, const QString& iconResource,
                                  QDockWidget* tabWith) {
  auto* dock = new QDockWidget(title, this);
  dock->setObjectName(objectName);
  dock->setWidget(panel);
  dock->setFeatures(QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetMovable |
                    QDockWidget::DockWidgetFloatable);
  if (!iconResource.isEmpty()) dock->toggleViewAction()->setIcon(themedIcon(iconResource));
  addDockWidget(area, dock);
  if (tabWith) tabifyDockWidget(tabWith, dock);
  panels_.push_back({dock, area, tabWith});
  if (viewMenu_)
    viewMenu_->insertAction(viewMenu_->actions().value(panels_.size() - 1),
                            dock->toggleViewAction());
  return dock;
}

QDockWidget* MainWindow::dock(const QString& objectName) const {
  for (const auto& p : panels_)
    if (p.dock->objectName() == objectName) return p.dock;
  return nullptr;
}

void MainWindow::buildPanels(std::shared_ptr<sim::RenderBackend> renderer) {
  scene_ = new SceneView3D(std::move(renderer), this);
  scene_->setEngineNominalRate(bridge_.nominalRateHz());
  auto* sceneDock =
      addPanel(scene_, tr("3D scene"), "sceneDock", Qt::LeftDockWidgetArea, ":/icons/cube.svg");
  const auto clock = [this] { return bridge_.engineTime(); };
  panTiltCamera_ = new CameraPanel("pantilt", clock, this);
  addPanel(panTiltCamera_, tr("Pan-tilt camera"), "panTiltCameraDock", Qt::RightDockWidgetArea,
           ":/icons/camera.svg");
  omniCamera_ = new CameraPanel("omni", clock, this);
  addPanel(omniCamera_, tr("Omni camera"), "omniCameraDock", Qt::RightDockWidgetArea,
           ":/icons/omni.svg");
  perception_ = new PerceptionPanel(bridge_.perception(), settings_, panTiltCamera_, this);
  addPanel(perception_, tr("Perception"), "perceptionDock", Qt::RightDockWidgetArea,
           ":/icons/omni.svg");
  connect(&bridge_, &EngineBridge::telemetryUpdated, perception_, &PerceptionPanel::showTelemetry);
  teleop_ = new TeleopPanel(this);
  addPanel(teleop_, tr("Teleoperation"), "teleopDock", Qt::BottomDockWidgetArea,
           ":/icons/joystick.svg");
  servo_ = new ServoPanel(settings_, this);
  addPanel(servo_, tr("Visual servoing"), "servoDock", Qt::LeftDockWidgetArea,
           ":/icons/camera.svg");
  // Global servoing over reference views (issue 8), a tab beside the servo panel.
  viewgraph_ = new ViewGraphPanel(settings_, this);
  addPanel(viewgraph_, tr("Global servoing"), "viewgraphDock", Qt::LeftDockWidgetArea,
           ":/icons/camera.svg", dock("servoDock"));
  // Replay a recording with two controllers side by side, a tab in the large left area.
  replay_ = new ReplayPanel(this);
  addPanel(replay_, tr("Replay"), "replayDock", Qt::LeftDockWidgetArea, ":/icons/replay.svg",
           sceneDock);

  if (bridge_.canTeach()) {
    teach_ = new TeachPanel(bridge_, settings_, this);
    addPanel(teach_, tr("Teach"), "teachDock", Qt::BottomDockWidgetArea, ":/icons/teach.svg");
    connect(&bridge_, &EngineBridge::telemetryUpdated, teach_, &TeachPanel::showTelemetry);
  }

  TeleopLimits limits = teleop_->limits();
  limits.maxV = settings_.value(kMaxVKey, limits.maxV).toDouble();
  limits.maxOmega =
      settings_.value(kMaxOmegaKey, limits.maxOmega / TeleopLimits::kDegree).toDouble() *
      TeleopLimits::kDegree;
  teleop_->setLimits(limits);
  keys_.setLimits(teleop_->limits());

  // The topological map of the operator database, in a tab behind the 3D scene.
  map_ = new MapPanel(this);
  addPanel(map_, tr("Map"), "mapDock", Qt::LeftDockWidgetArea, {}, sceneDock);
  sceneDock->raise();
  connect(map_, &MapPanel::message, status_, &QStatusBar::showMessage);
  if (!info_.databasePath.isEmpty()) map_->openDatabase(info_.databasePath);
  if (teach_)  // a taught waypoint appears in the map view at once, on the map being taught
    connect(teach_, &TeachPanel::waypointCaptured, map_, [this](qint64 mapId, qint64) {
      map_->reloadMap();
      if (map_->document().mapId() != mapId) map_->openMap(mapId);
    });
  connect(&bridge_, &EngineBridge::telemetryUpdated, map_, &MapPanel::showTelemetry);

  // The mission console, a tab behind Perception; goals come from the map's context menu.
  if (bridge_.missionHost()) {
    mission_ = new MissionPanel(bridge_.missionHost(), this);
    addPanel(mission_, tr("Mission"), "missionDock", Qt::RightDockWidgetArea, {},
             dock("perceptionDock"));
    map_->setMissionActionsEnabled(true);
    auto useShownMap = [this] {
      return mission_->useMap(map_->document().databasePath().toStdString(),
                              map_->document().mapId());
    };
    connect(map_, &MapPanel::goHereRequested, this,
            [this, useShownMap](qint64 node, const QString& name) {
              if (!useShownMap()) return;
              mission_->clearGoals();
              mission_->addGoal(node, name);
              mission_->launchQueue();
              dock("missionDock")->raise();
            });
    connect(map_, &MapPanel::queueHereRequested, this,
            [this, useShownMap](qint64 node, const QString& name) {
              if (!useShownMap()) return;
              mission_->addGoal(node, name);
              dock("missionDock")->raise();
            });
    connect(map_, &MapPanel::relocalizeAtRequested, this,
            [this, useShownMap](qint64 node, const QString& name) {
              if (useShownMap()) mission_->relocalizeAt(node, name);
            });
    connect(
        mission_, &MissionPanel::routeChanged, this,
        [this](const std::vector<std::int64_t>& nodes) { map_->view()->setPlannedPath(nodes); });
    connect(mission_, &MissionPanel::message, status_, &QStatusBar::showMessage);
    auto showShownMap = [this] {
      mission_->showMap(map_->document().databasePath().toStdString(), map_->document().mapId());
    };
    connect(&map_->document(), &MapDocument::graphChanged, this, showShownMap);
    showShownMap();
    connect(&bridge_, &EngineBridge::telemetryUpdated, mission_, &MissionPanel::showTelemetry);
  }

  connect(&bridge_, &EngineBridge::telemetryUpdated, scene_, &SceneView3D::showTelemetry);
  connect(&bridge_, &EngineBridge::telemetryUpdated, panTiltCamera_, &CameraPanel::showTelemetry);
  connect(&bridge_, &EngineBridge::telemetryUpdated, omniCamera_, &CameraPanel::showTelemetry);
  connect(&bridge_, &EngineBridge::telemetryUpdated, teleop_, &TeleopPanel::showTelemetry);
  connect(&bridge_, &EngineBridge::telemetryUpdated, status_, &OperatorStatusBar::showTelemetry);
}

void MainWindow::launchMission(qint64 nodeId) {
  if (!mission_) return;
  const auto* n = map_->document().node(nodeId);
  emit map_->goHereRequested(
      nodeId, n ? QStringLiteral("node %1 '%2'").arg(nodeId).arg(QString::fromStdString(n->name))
                : QStringLiteral("node %1").arg(nodeId));
}

void MainWindow::buildMenus() {
  auto* file = menuBar()->addMenu(tr("&File"));
  fileMenu_ = file;
  connectAction_ = file->addAction(tr("&Connect to hardware…"), this, [this] {
    if (connectHandler_) connectHandler_();
  });
  connectAction_->setShortcut(QKeySequence(tr("Ctrl+Shift+H")));
  connectAction_->setToolTip(tr("Pick, edit or save a hardware profile and switch to its devices"));
  connectAction_->setEnabled(false);
  file->addSeparator();
  auto* quit = file->addAction(themedIcon(":/icons/quit.svg"), tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  auto* edit = menuBar()->addMenu(tr("&Edit"));
  for (auto* a : map_->editActions()) {
    if (a)
      edit->addAction(a);
    else
      edit->addSeparator();
  }

  viewMenu_ = menuBar()->addMenu(tr("&View"));
  for (const auto& p : panels_) viewMenu_->addAction(p.dock->toggleViewAction());
  viewMenu_->addSeparator();
  viewMenu_->addAction(scene_->followAction());
  viewMenu_->addAction(scene_->topDownAction());
  viewMenu_->addAction(scene_->resetViewAction());
  viewMenu_->addSeparator();
  auto* reset = viewMenu_->addAction(themedIcon(":/icons/reset_layout.svg"), tr("Reset &layout"),
                                     this, &MainWindow::resetLayout);
  reset->setShortcut(QKeySequence(tr("Ctrl+Shift+R")));
  reset->setToolTip(tr("Put every panel back in its default place"));

  perception_->populateMenu(menuBar()->addMenu(tr("&Perception")));

  auto* robot = menuBar()->addMenu(tr("&Robot"));
  auto* stop = robot->addAction(themedIcon(":/icons/estop.svg", true), tr("&Emergency stop\tSpace"),
                                &bridge_, &EngineBridge::emergencyStop);
  stop->setToolTip(tr("Latch the emergency stop; only the Resume button clears it"));

  if (teach_) {
    auto* teachMenu = menuBar()->addMenu(tr("&Teach"));
    teachMenu->addAction(teach_->captureAction());
  }

  auto* help = menuBar()->addMenu(tr("&Help"));
  auto* keysAction = help->addAction(themedIcon(":/icons/keyboard.svg"), tr("&Keyboard shortcuts"),
                                     this, &MainWindow::showShortcuts);
  keysAction->setShortcuts({QKeySequence::HelpContents, QKeySequence(Qt::Key_Question)});
  help->addAction(themedIcon(":/icons/info.svg"), tr("&About VisNav"), this,
                  [this] { showAboutDialog(this, info_); });
  help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);

  operatorBar_->insertAction(operatorBar_->actions().value(2), reset);
  operatorBar_->insertAction(operatorBar_->actions().value(3), keysAction);
  for (auto* a : {reset, keysAction})
    if (auto* b = qobject_cast<QToolButton*>(operatorBar_->widgetForAction(a)))
      b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
}

void MainWindow::wireInput() {
  keyFilter_ = std::make_unique<OperatorKeyFilter>(this, keys_, [this] {
    bridge_.emergencyStop();
    servo_->stop();  // the servo camera stops with everything else
    viewgraph_->stop();
  });
  qApp->installEventFilter(keyFilter_.get());

  connect(&keys_, &KeyboardTeleop::twistHeld, &bridge_,
          [this](geometry::Twist2D t) { bridge_.holdTwist(TwistSource::Keyboard, t); });
  connect(&keys_, &KeyboardTeleop::twistReleased, &bridge_,
          [this] { bridge_.releaseTwist(TwistSource::Keyboard); });
  connect(&keys_, &KeyboardTeleop::panTiltHeld, &bridge_, [this](double pan, double tilt) {
    teleop_->panTiltGoto()->cancel();  // the keys take over from a slider target
    bridge_.holdPanTiltRates(PanTiltSource::Keyboard, pan, tilt);
  });
  connect(&keys_, &KeyboardTeleop::panTiltReleased, &bridge_,
          [this] { bridge_.releasePanTilt(PanTiltSource::Keyboard); });

  auto* joystick = teleop_->joystick();
  connect(joystick, &JoystickWidget::twistHeld, &bridge_,
          [this](geometry::Twist2D t) { bridge_.holdTwist(TwistSource::Joystick, t); });
  connect(joystick, &JoystickWidget::twistReleased, &bridge_,
          [this] { bridge_.releaseTwist(TwistSource::Joystick); });
  auto* go = teleop_->panTiltGoto();
  connect(go, &PanTiltGoto::ratesHeld, &bridge_, [this](double pan, double tilt) {
    bridge_.holdPanTiltRates(PanTiltSource::Slider, pan, tilt);
  });
  connect(go, &PanTiltGoto::released, &bridge_,
          [this] { bridge_.releasePanTilt(PanTiltSource::Slider); });

  gamepad_ = new GamepadInput(this);
  gamepadTeleop_ = new GamepadTeleop(bridge_, this);
  gamepadTeleop_->setLimits(teleop_->limits());
  connect(gamepad_, &GamepadInput::stateChanged, gamepadTeleop_, &GamepadTeleop::apply);
  connect(gamepadTeleop_, &GamepadTeleop::commandChanged, teleop_, &TeleopPanel::showGamepad);
  connect(gamepad_, &GamepadInput::connectionChanged, this, [this](const QString& name) {
    status_->showMessage(name.isEmpty() ? tr("Gamepad disconnected")
                                        : tr("Gamepad connected: %1 (hold LB to drive)").arg(name),
                         5000);
  });
  if (!gamepad_->available()) teleop_->gamepadLabel()->setText(gamepad_->error());

  connect(teleop_, &TeleopPanel::limitsChanged, this, [this](TeleopLimits l) {
    keys_.setLimits(l);
    gamepadTeleop_->setLimits(l);
    settings_.setValue(kMaxVKey, l.maxV);
    settings_.setValue(kMaxOmegaKey, l.maxOmega / TeleopLimits::kDegree);
  });
  connect(&bridge_, &EngineBridge::heldInputDropped, this, [this, joystick, go] {
    keys_.releaseAll();
    gamepadTeleop_->dropHeld();
    joystick->recentre();
    go->cancel();
  });
}

void MainWindow::showTelemetry(const TelemetryPtr& t) {
  const bool stopped = banner_->showTelemetry(t);
  if (stopped == bannerBar_->isHidden()) bannerBar_->setVisible(stopped);
}

void MainWindow::applyDefaultLayout() {
  for (const auto& p : panels_) {
    p.dock->setFloating(false);
    removeDockWidget(p.dock);
  }
  for (const auto& p : panels_) {
    addDockWidget(p.area, p.dock);
    if (p.tabWith) tabifyDockWidget(p.tabWith, p.dock);
    p.dock->show();
  }
  for (const auto& p : panels_)
    if (p.tabWith) p.tabWith->raise();
  if (teach_) {  // Teach shares the bottom with Teleoperation as a tab; teleop stays in front
    tabifyDockWidget(dock("teleopDock"), dock("teachDock"));
    dock("teleopDock")->raise();
  }
  tabifyDockWidget(dock("sceneDock"), dock("servoDock"));  // servo shares the large left area
  // global servoing beside it
  tabifyDockWidget(dock("servoDock"), dock("viewgraphDock"));
  dock("sceneDock")->raise();
  if (mission_) dock("perceptionDock")->raise();  // the mission console is the tab behind it
  operatorBar_->show();
  sizeDefaultDocks();
}

void MainWindow::sizeDefaultDocks() {
  // 3D view large on the left and centre, cameras stacked on the right, teleop at the bottom.
  QList<QDockWidget*> left, right, bottom;
  for (const auto& p : panels_) {
    if (p.area == Qt::LeftDockWidgetArea) left << p.dock;
    if (p.area == Qt::RightDockWidgetArea) right << p.dock;
    if (p.area == Qt::BottomDockWidgetArea) bottom << p.dock;
  }
  const int w = width(), h = height();
  if (!left.isEmpty() && !right.isEmpty())
    resizeDocks({left.first(), right.first()}, {w * 60 / 100, w * 40 / 100}, Qt::Horizontal);
  if (right.size() > 1) {
    QList<int> sizes(right.size(), h / right.size());
    resizeDocks(right, sizes, Qt::Vertical);
  }
  if (!bottom.isEmpty() && !left.isEmpty()) {
    const int teleopHeight = bottom.first()->sizeHint().height();
    resizeDocks({left.first(), bottom.first()}, {h - teleopHeight, teleopHeight}, Qt::Vertical);
  }
}

void MainWindow::restoreLayout() {
  applyDefaultLayout();
  const QRect screen = QGuiApplication::primaryScreen()
                           ? QGuiApplication::primaryScreen()->availableGeometry()
                           : QRect(0, 0, 1600, 1000);
  const auto defaultGeometry = [&] {
    resize(screen.width() * 9 / 10, screen.height() * 9 / 10);
    move(screen.center() - rect().center());
  };
  switch (layoutStore_.restore(*this)) {
    case WindowLayoutStore::Restored::Yes:
      break;
    case WindowLayoutStore::Restored::NothingSaved:
      defaultGeometry();
      defaultSizesPending_ = true;
      break;
    case WindowLayoutStore::Restored::Corrupt:
      defaultGeometry();
      applyDefaultLayout();
      defaultSizesPending_ = true;
      status_->showMessage(tr("The saved window layout could not be restored (damaged, or from "
                              "another version); using the default layout."),
                           30000);
      break;
  }
}

void MainWindow::resetLayout() {
  applyDefaultLayout();
  QTimer::singleShot(0, this, &MainWindow::sizeDefaultDocks);
  status_->showMessage(tr("Layout reset to the default."), 5000);
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  if (!shownOnce_) {
    shownOnce_ = true;
    if (defaultSizesPending_) QTimer::singleShot(0, this, &MainWindow::sizeDefaultDocks);
    defaultSizesPending_ = false;
  }
}

void MainWindow::closeEvent(QCloseEvent* event) {
  layoutStore_.save(*this);
  QMainWindow::closeEvent(event);
}

QMenu* MainWindow::createPopupMenu() {
  auto* menu = new QMenu(this);
  for (const auto& p : panels_) menu->addAction(p.dock->toggleViewAction());
  return menu;
}

void MainWindow::showShortcuts() {
  ShortcutSheet sheet(this);
  sheet.exec();
}

void MainWindow::warmUpRendering() {
  // Wait (at most 2 s) until the window is on screen at its final size, so the warm-up render
  // has the size the 3D view will keep.
  QElapsedTimer waited;
  waited.start();
  while (windowHandle() && !windowHandle()->isExposed() && waited.elapsed() < 2000)
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
  for (int i = 0; i < 3; ++i) QCoreApplication::processEvents();  // lay out, size the docks
  scene_->warmUp();
}

void MainWindow::scheduleScreenshot(const QString& file, int delayMs) {
  QTimer::singleShot(delayMs, this, [this, file] {
    const bool saved = grab().save(file, "PNG");
    if (!saved) qWarning("visnav: could not write the screenshot %s", qPrintable(file));
    QCoreApplication::exit(saved ? 0 : 1);
  });
}

}  // namespace visnav::ui
