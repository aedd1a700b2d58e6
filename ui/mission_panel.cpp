#include "mission_panel.h"

#include <QAction>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPainter>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>
#include <cmath>
#include <numbers>
#include <utility>

#include "behaviour_task.h"
#include "gripper_alignment.h"
#include "gripper_step.h"
#include "mission_host.h"
#include "perception_overlays.h"
#include "status_colours.h"
#include "visnav/mission/mission_status.h"
#include "visnav/store/database.h"
#include "visnav/store/mission_repository.h"
#include "visnav/store/store_error.h"

namespace visnav::ui {

/// The ttc grid of the newest perception frame (perception_overlays), with the eq. 3.6 heading.
class TtcMiniView : public QWidget {
 public:
  explicit TtcMiniView(QWidget* parent) : QWidget(parent) {
    setMinimumSize(200, 90);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setFixedHeight(100);
  }
  void show(std::shared_ptr<const vision::PerceptionFrame> f) {
    frame_ = std::move(f);
    update();
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    p.fillRect(rect(), QColor(40, 42, 46));
    const auto* m =
        frame_ && frame_->motion && frame_->motion->omni ? frame_->motion.get() : nullptr;
    if (!m) {
      p.setPen(QColor(190, 190, 190));
      p.drawText(rect(), Qt::AlignCenter, tr("no ttc grid (perception off)"));
      return;
    }
    paintTtcGrid(p, m->ttc, size());
    if (m->ttc.headingColumn >= 0) {
      const double x = (m->ttc.headingColumn + 0.5) * width() / std::max(1, m->ttc.cols);
      p.setPen(QPen(QColor(80, 200, 255), 2));
      p.drawLine(QPointF(x, height()), QPointF(x, height() * 0.55));
    }
  }

 private:
  std::shared_ptr<const vision::PerceptionFrame> frame_;
};

namespace {

QString fmt(const std::optional<double>& v, int decimals) {
  return v ? QString::number(*v, 'f', decimals) : QStringLiteral("—");
}

/// Mobile manipulation: "cereal box 0.15 mm 0.04°", the object alone when it was not aligned.
QString gripperCell(const store::MissionRunNumbers& n) {
  if (!n.alignmentObject) return QStringLiteral("—");
  QString text = QString::fromStdString(*n.alignmentObject);
  if (n.alignmentErrorMm && n.alignmentErrorDeg)
    text += QStringLiteral(" %1 mm %2°")
                .arg(*n.alignmentErrorMm, 0, 'f', 2)
                .arg(*n.alignmentErrorDeg, 0, 'f', 2);
  return text;
}

QString outcomeLabel(const std::optional<store::MissionOutcome>& o) {
  if (!o) return QObject::tr("running / no end");
  switch (*o) {
    case store::MissionOutcome::Succeeded:
      return QObject::tr("arrived");
    case store::MissionOutcome::Failed:
      return QObject::tr("failed");
    case store::MissionOutcome::Aborted:
      return QObject::tr("aborted");
  }
  return {};
}

QColor stateColour(mission::MissionState s) {
  using mission::MissionState;
  switch (s) {
    case MissionState::Done:
      return status::ok();
    case MissionState::Failed:
    case MissionState::Aborted:
    case MissionState::EStopped:
      return status::emergencyRed();
    case MissionState::Paused:
    case MissionState::Lost:
    case MissionState::AwaitingOperator:
      return status::warning();
    default:
      return QColor(96, 100, 110);
  }
}

}  // namespace

MissionPanel::MissionPanel(std::shared_ptr<app::MissionHost> host, QWidget* parent)
    : QWidget(parent), host_(std::move(host)) {
  setObjectName("missionPanel");
  auto action = [this](const QString& text, Qt::Key key, const QString& name) {
    auto* a = new QAction(text, this);
    a->setObjectName(name);
    a->setShortcut(QKeySequence(key));
    a->setShortcutContext(Qt::WindowShortcut);
    a->setToolTip(text + QStringLiteral(" (") + QKeySequence(key).toString() + ")");
    addAction(a);
    return a;
  };
  launch_ = action(tr("Launch"), Qt::Key_F5, "missionLaunch");
  pause_ = action(tr("Pause"), Qt::Key_F6, "missionPause");
  resume_ = action(tr("Resume"), Qt::Key_F7, "missionResume");
  abort_ = action(tr("Abort"), Qt::Key_F8, "missionAbort");
  relocalizeHere_ = action(tr("Relocalize"), Qt::Key_F9, "missionRelocalizeHere");
  relocalizeHere_->setToolTip(
      tr("Relocalize here (F9): forget the last node and localize over the whole map; to say "
         "where the robot is, right-click its node on the map"));
  connect(launch_, &QAction::triggered, this, &MissionPanel::launchQueue);
  connect(pause_, &QAction::triggered, this, [this] {
    if (auto m = host_->mission()) m->pause();
  });
  connect(resume_, &QAction::triggered, this, [this] {
    if (auto m = host_->mission()) m->resume();
  });
  connect(abort_, &QAction::triggered, this, [this] {
    if (auto m = host_->mission()) m->abort("operator abort (mission console)");
  });
  connect(relocalizeHere_, &QAction::triggered, this, [this] {
    if (auto m = host_->mission()) m->relocalize(0);
  });

  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(4, 4, 4, 4);

  // Goal queue and the mission buttons.
  auto* top = new QHBoxLayout;
  queue_ = new QListWidget(this);
  queue_->setObjectName("missionGoalQueue");
  queue_->setMaximumHeight(fontMetrics().height() * 4);
  queue_->setToolTip(
      tr("Goals in order; add them with \"Go here\" / \"Add to goal queue\" in "
         "the map's context menu"));
  top->addWidget(queue_, 1);
  auto* buttons = new QVBoxLayout;
  auto *row1 = new QHBoxLayout, *row2 = new QHBoxLayout;
  for (auto [a, row] :
       {std::pair{launch_, row1}, std::pair{pause_, row1}, std::pair{relocalizeHere_, row1},
        std::pair{resume_, row2}, std::pair{abort_, row2}}) {
    auto* b = new QToolButton(this);
    b->setDefaultAction(a);
    b->setToolButtonStyle(Qt::ToolButtonTextOnly);
    b->setMinimumWidth(fontMetrics().horizontalAdvance("Resume") * 3 / 2);
    b->setFocusPolicy(Qt::NoFocus);
    row->addWidget(b);
  }
  auto* clear = new QToolButton(this);
  clear->setText(tr("Clear"));
  clear->setToolTip(tr("Empty the goal queue"));
  connect(clear, &QToolButton::clicked, this, &MissionPanel::clearGoals);
  row2->addWidget(clear);
  buttons->addLayout(row1);
  buttons->addLayout(row2);
  top->addLayout(buttons);
  outer->addLayout(top);

  // Mobile manipulation (simulation): the workcell's products and the step after arriving.
  gripper_ = new GripperStep(this);
  auto* arm = new QHBoxLayout;
  auto* alignLabel = new QLabel(tr("After arriving, align the gripper with"), this);
  alignWith_ = new QComboBox(this);
  alignWith_->setObjectName("missionAlignWith");
  alignLabel->setBuddy(alignWith_);
  teachProducts_ = new QPushButton(tr("Teach products here"), this);
  teachProducts_->setObjectName("missionTeachProducts");
  teachProducts_->setFocusPolicy(Qt::NoFocus);
  gripperBar_ = new QProgressBar(this);
  gripperBar_->setObjectName("missionGripperProgress");
  gripperBar_->setFormat(tr("training %p %"));
  gripperBar_->setMaximumWidth(fontMetrics().horizontalAdvance("training 100 %") * 2);
  gripperBar_->hide();
  arm->addWidget(alignLabel);
  arm->addWidget(alignWith_, 1);
  arm->addWidget(teachProducts_);
  arm->addWidget(gripperBar_);
  outer->addLayout(arm);
  connect(teachProducts_, &QPushButton::clicked, this, &MissionPanel::teachProducts);
  connect(gripper_, &GripperStep::progress, this, [this](int done, int total) {
    gripperBar_->setRange(0, std::max(1, total));
    gripperBar_->setValue(done);
  });
  connect(gripper_, &GripperStep::taught, this, [this](const QStringList& lines) {
    for (const auto& l : lines) logLine(tr("taught product %1").arg(l));
    refreshProducts();
    emit message(tr("Products taught: %n", nullptr, int(lines.size())), 4000);
  });
  connect(gripper_, &GripperStep::aligned, this, [this](const QString& line, bool ok) {
    logLine(line);
    gripperState_ = ok ? tr("gripper aligned") : tr("gripper not aligned: run failed");
    gripperColour_ = ok ? status::ok() : status::emergencyRed();
    paintState();
    reloadRuns();
    emit message(line, 6000);
  });
  connect(gripper_, &GripperStep::failed, this, [this](const QString& why) {
    logLine(tr("gripper: %1").arg(why));
    if (!gripperState_.isEmpty()) {  // the step itself failed (not teaching)
      gripperState_ = tr("gripper step failed");
      gripperColour_ = status::emergencyRed();
    }
    paintState();
    reloadRuns();
  });
  connect(gripper_, &GripperStep::busyChanged, this, [this](bool busy) {
    if (!busy) {
      teaching_ = false;
      gripperBar_->hide();
    }
    refreshQueue();
    refreshGripperControls();
  });

  // Live state.
  auto* live = new QGroupBox(tr("Live"), this);
  auto* form = new QFormLayout(live);
  state_ = new QLabel(tr("idle"), live);
  state_->setObjectName("missionState");
  QFont bold = state_->font();
  bold.setBold(true);
  state_->setFont(bold);
  runState_ = state_->text();
  runColour_ = stateColour(mission::MissionState::Idle);
  edge_ = new QLabel(tr("—"), live);
  edge_->setWordWrap(true);
  eta_ = new QLabel(tr("—"), live);
  routeBar_ = new QProgressBar(live);
  routeBar_->setObjectName("missionRouteProgress");
  routeBar_->setRange(0, 1000);
  routeBar_->setFormat("%p %");
  edgeBar_ = new QProgressBar(live);
  edgeBar_->setRange(0, 1000);
  edgeBar_->setFormat("%p %");
  form->addRow(tr("State"), state_);
  form->addRow(tr("Edge"), edge_);
  form->addRow(tr("Route"), routeBar_);
  form->addRow(tr("Edge progress"), edgeBar_);
  form->addRow(tr("ETA"), eta_);
  outer->addWidget(live);

  auto* middle = new QHBoxLayout;
  layers_ = new QListWidget(this);
  layers_->setObjectName("missionLayers");
  layers_->setToolTip(
      tr("Subsumption view: layers of the running stack, highest first; green "
         "holds the motors, amber claims them too"));
  // Room for a whole stack (up to seven layers and a fault line) without scrolling; long
  // reasons wrap instead of hiding behind a horizontal scroll bar.
  layers_->setWordWrap(true);
  layers_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  layers_->setMinimumHeight(fontMetrics().height() * 8);
  layers_->setMaximumHeight(fontMetrics().height() * 11);
  middle->addWidget(layers_, 1);
  ttc_ = new TtcMiniView(this);
  middle->addWidget(ttc_, 1);
  outer->addLayout(middle);

  auto* split = new QSplitter(Qt::Vertical, this);
  log_ = new QPlainTextEdit(split);
  log_->setObjectName("missionLog");
  log_->setReadOnly(true);
  log_->setMaximumBlockCount(2000);
  log_->setPlaceholderText(tr("Run log"));
  runs_ = new QTableWidget(0, 9, split);
  runs_->setObjectName("missionRuns");
  runs_->setHorizontalHeaderLabels({tr("Started"), tr("Goal"), tr("Outcome"), tr("Duration s"),
                                    tr("Distance m"), tr("Min ttc s"), tr("Lateral m"),
                                    tr("Heading °"), tr("Gripper")});
  runs_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  runs_->horizontalHeader()->setStretchLastSection(true);
  // The goal's name can be long: a fixed width, elided (the whole text in the tooltip).
  runs_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Interactive);
  runs_->horizontalHeader()->resizeSection(1, 150);
  runs_->verticalHeader()->hide();
  runs_->setWordWrap(false);
  runs_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  runs_->setSelectionBehavior(QAbstractItemView::SelectRows);
  split->addWidget(log_);
  split->addWidget(runs_);
  outer->addWidget(split, 1);
  refreshQueue();
  refreshProducts();
}

MissionPanel::~MissionPanel() = default;

void MissionPanel::showMap(const std::filesystem::path& database, std::int64_t mapId) {
  if (database == database_ && mapId == mapId_) return;
  database_ = database;
  mapId_ = mapId;
  reloadRuns();
  refreshProducts();
}

bool MissionPanel::useMap(const std::filesystem::path& database, std::int64_t mapId) {
  if (database == installedDatabase_ && mapId == installedMap_ && host_->mission()) return true;
  try {
    host_->install(app::missionSetupFor(database, mapId, host_->registrationFor(database, mapId)));
  } catch (const std::exception& e) {
    logLine(tr("cannot run missions on map %1: %2").arg(mapId).arg(e.what()));
    return false;
  }
  installedDatabase_ = database_ = database;
  installedMap_ = mapId_ = mapId;
  clearGoals();
  eventsShown_ = 0;
  reloadRuns();
  refreshProducts();
  return true;
}

void MissionPanel::attachInstalled(const std::filesystem::path& database, std::int64_t mapId) {
  installedDatabase_ = database_ = database;
  installedMap_ = mapId_ = mapId;
  eventsShown_ = 0;
  refreshQueue();
  reloadRuns();
  refreshProducts();
}

void MissionPanel::addGoal(std::int64_t nodeId, const QString& name) {
  goals_.push_back(nodeId);
  goalNames_.push_back(name);
  refreshQueue();
}

void MissionPanel::clearGoals() {
  goals_.clear();
  goalNames_.clear();
  refreshQueue();
}

void MissionPanel::refreshQueue() {
  queue_->clear();
  for (std::size_t i = 0; i < goals_.size(); ++i)
    queue_->addItem(QStringLiteral("%1. %2").arg(i + 1).arg(goalNames_[i]));
  // Not while the arm works: the base stays where it docked.
  launch_->setEnabled(!goals_.empty() && host_->mission() && !gripper_->busy());
  relocalizeHere_->setEnabled(host_->mission() != nullptr);
}

void MissionPanel::relocalizeAt(std::int64_t nodeId, const QString& name) {
  auto m = host_->mission();
  if (!m) return;
  try {
    m->relocalize(nodeId);
  } catch (const std::exception& e) {
    logLine(tr("relocalize refused: %1").arg(e.what()));
    return;
  }
  emit message(tr("Localization continues from %1").arg(name), 4000);
}

void MissionPanel::launchQueue() {
  auto m = host_->mission();
  if (!m || goals_.empty()) return;
  try {
    m->launch(goals_);
  } catch (const std::exception& e) {
    logLine(tr("launch refused: %1").arg(e.what()));
    return;
  }
  log_->clear();
  eventsShown_ = 0;
  alignObject_ = alignWith_->currentData().toString().toStdString();
  alignSawActive_ = false;
  gripperState_.clear();
  if (!alignObject_.empty())
    logLine(tr("after arriving: align the gripper with '%1'")
                .arg(QString::fromStdString(alignObject_)));
  emit message(tr("Mission launched: %n goal(s)", nullptr, int(goals_.size())), 4000);
  clearGoals();
}

void MissionPanel::logLine(const QString& line) {
  log_->appendPlainText(line);
}

void MissionPanel::showTelemetry(const TelemetryPtr& t) {
  if (!t) return;
  ttc_->show(perceptionOf(t));
  const bool hadTruth = truth_.has_value();
  truth_ = t->groundTruth ? std::optional(t->groundTruth->pose) : std::nullopt;
  const auto st = t->products.get<mission::MissionStatus>(app::kMissionProduct);
  const auto nav = t->products.get<app::NavigationDecision>(app::kNavigationProduct);
  pause_->setEnabled(st && !mission::isTerminal(st->state) &&
                     st->state != mission::MissionState::Idle &&
                     st->state != mission::MissionState::Paused);
  resume_->setEnabled(st && (st->state == mission::MissionState::Paused ||
                             st->state == mission::MissionState::EStopped));
  abort_->setEnabled(st && !mission::isTerminal(st->state) &&
                     st->state != mission::MissionState::Idle);
  const bool active =
      st && !mission::isTerminal(st->state) && st->state != mission::MissionState::Idle;
  if (active != missionActive_ || truth_.has_value() != hadTruth) {
    missionActive_ = active;
    refreshGripperControls();
  }
  if (!st) return;

  QString state = QString::fromUtf8(mission::stateName(st->state).data());
  if (st->state == mission::MissionState::Traversing)
    state += tr(" — edge %1 of %2").arg(st->leg + 1).arg(st->legs);
  if (st->state == mission::MissionState::Paused || st->state == mission::MissionState::Lost)
    state += tr(" (was %1)").arg(QString::fromUtf8(mission::stateName(st->interrupted).data()));
  if (st->state == mission::MissionState::Lost)
    state += tr(", attempt %1").arg(st->relocalizationAttempt);
  runState_ = state;
  runColour_ = stateColour(st->state);
  runFinished_ = st->finished();
  paintState();
  QString edge = st->edgeFrom ? tr("node %1 → node %2").arg(st->edgeFrom).arg(st->edgeTo)
                              : QStringLiteral("—");
  if (!st->behaviours.empty()) {
    QStringList b;
    for (const auto& s : st->behaviours) b << QString::fromStdString(s);
    edge += QStringLiteral(" [") + b.join(", ") + "]";
  }
  edge_->setText(edge);
  routeBar_->setValue(int(std::lround(st->routeProgress * 1000)));
  edgeBar_->setValue(int(std::lround(st->edgeProgress * 1000)));
  eta_->setText(st->etaSeconds ? tr("%1 s").arg(*st->etaSeconds, 0, 'f', 0) : QStringLiteral("—"));

  // Subsumption view.
  layers_->clear();
  if (nav && nav->enabled) {
    for (const auto& l : nav->decision.layers) {
      auto* item = new QListWidgetItem(
          QString::fromStdString(l.name) +
              (l.reason.empty() ? QString()
                                : QStringLiteral(": ") + QString::fromStdString(l.reason)),
          layers_);
      item->setToolTip(item->text());
      const QColor c = l.winner ? status::ok() : l.active ? status::warning() : QColor();
      if (c.isValid()) {
        item->setBackground(c);
        item->setForeground(status::badgeText());
      }
    }
    if (!nav->decision.fault.empty())
      new QListWidgetItem(QStringLiteral("FAULT: ") + QString::fromStdString(nav->decision.fault),
                          layers_);
  } else {
    new QListWidgetItem(tr("(no layer stack running)"), layers_);
  }

  // Run log: the new events of this run.
  if (st->events.size() < eventsShown_) eventsShown_ = 0;  // a new run began
  for (; eventsShown_ < st->events.size(); ++eventsShown_)
    logLine(QString::fromStdString(st->events[eventsShown_].line()));
  if (!st->storeError.empty() && lastRunId_ != -1) {
    logLine(tr("run not stored: %1").arg(QString::fromStdString(st->storeError)));
    lastRunId_ = -1;
  }
  if (st->route != lastRoute_) {
    lastRoute_ = st->route;
    emit routeChanged(lastRoute_);
  }
  const bool finished = mission::isTerminal(st->state);
  if (finished && !lastFinished_) reloadRuns();  // the run row was just written
  lastFinished_ = finished;
  alignIfArrived(*st);
}

void MissionPanel::paintState() {
  // After arriving, the gripper step's state overrides the run's.
  const bool gripper = runFinished_ && !gripperState_.isEmpty();
  state_->setText(gripper ? runState_ + QStringLiteral(" — ") + gripperState_ : runState_);
  state_->setStyleSheet(status::badgeStyle(gripper ? gripperColour_ : runColour_));
}

void MissionPanel::alignIfArrived(const mission::MissionStatus& st) {
  if (alignObject_.empty()) return;
  if (!st.finished()) {
    alignSawActive_ = alignSawActive_ || st.state != mission::MissionState::Idle;
    return;
  }
  if (!alignSawActive_) return;  // still the previous mission's end
  const QString object = QString::fromStdString(alignObject_);
  const std::string name = std::exchange(alignObject_, {});
  auto m = host_->mission();
  const auto runs = m ? m->storedRuns() : std::vector<std::int64_t>{};
  if (st.state != mission::MissionState::Done) {
    logLine(tr("gripper: not aligning with '%1': the mission ended %2")
                .arg(object, QString::fromUtf8(mission::stateName(st.state).data())));
    return;
  }
  if (runs.empty() || installedDatabase_.empty()) {
    logLine(tr("gripper: not aligning with '%1': the run was not stored").arg(object));
    return;
  }
  if (!truth_) {
    logLine(tr("gripper: not aligning with '%1': the simulated workcell needs the simulator "
               "(no arm plugin on hardware)")
                .arg(object));
    return;
  }
  logLine(tr("aligning the gripper with '%1'…").arg(object));
  gripperState_ = tr("aligning the gripper…");
  gripperColour_ = status::warning();
  paintState();
  gripper_->align(installedDatabase_, installedMap_, runs.back(), name, *truth_);
}

void MissionPanel::refreshProducts() {
  const QString current = alignWith_->currentData().toString();
  alignWith_->clear();
  alignWith_->addItem(tr("— (no gripper step)"), QString());
  if (!database_.empty() && mapId_) {
    try {
      auto db = store::Database::open(database_, store::OpenMode::MustExist);
      for (const auto& name : app::workcellObjects(db, mapId_))
        alignWith_->addItem(QString::fromStdString(name), QString::fromStdString(name));
    } catch (const std::exception& e) {
      logLine(tr("products: %1").arg(e.what()));
    }
  }
  const int keep = alignWith_->findData(current);
  alignWith_->setCurrentIndex(std::max(0, keep));
  refreshGripperControls();
}

void MissionPanel::refreshGripperControls() {
  const bool busy = gripper_->busy();
  const bool teaching = busy && teaching_;
  teachProducts_->setText(teaching ? tr("Stop teaching") : tr("Teach products here"));
  teachProducts_->setEnabled(teaching ||
                             (!busy && truth_ && mapId_ && !database_.empty() && !missionActive_));
  teachProducts_->setToolTip(
      truth_ ? tr("Store the workcell's products (cereal box, tea box) with this map: their "
                  "reference views with the arm and a trained cost model each, with the workcell "
                  "where the robot stands now; drive to the dock first. About half a minute.")
             : tr("Simulation only: the workcell and its arm are simulated; a real arm needs a "
                  "hardware plugin"));
  alignWith_->setEnabled(!busy && truth_ && alignWith_->count() > 1);
  alignWith_->setToolTip(
      !truth_ ? tr("Simulation only: the workcell and its arm are simulated")
      : alignWith_->count() > 1
          ? tr("Mobile manipulation: when the mission ends at its goal, the arm recognises the "
               "object on the table and servos its camera to the object's pre-grasp view (global "
               "servoing over its reference views); the result goes to the run log and the "
               "Gripper column")
          : tr("No products on this map: drive to the dock and press Teach products here"));
}

void MissionPanel::teachProducts() {
  if (gripper_->busy()) {
    gripper_->stop();
    return;
  }
  if (!truth_ || !mapId_) return;
  gripperBar_->setRange(0, 0);
  gripperBar_->setValue(0);
  gripperBar_->show();
  teaching_ = true;
  const auto& p = *truth_;
  logLine(tr("teaching the products at x %1 m, z %2 m, heading %3°")
              .arg(p.x, 0, 'f', 2)
              .arg(p.z, 0, 'f', 2)
              .arg(p.theta * 180.0 / std::numbers::pi, 0, 'f', 1));
  if (!gripper_->teachProducts(database_, mapId_, p)) {
    teaching_ = false;
    gripperBar_->hide();
  }
  refreshGripperControls();
}

void MissionPanel::reloadRuns() {
  runs_->setRowCount(0);
  if (database_.empty() || !mapId_) return;
  try {
    auto db = store::Database::open(database_, store::OpenMode::MustExist);
    store::MissionRepository repo(db);
    std::vector<std::pair<store::MissionRecord, store::MissionRunRecord>> rows;
    for (const auto& m : repo.missions(mapId_))
      for (const auto& r : repo.runs(m.id)) rows.emplace_back(m, r);
    std::sort(rows.begin(), rows.end(),
              [](const auto& a, const auto& b) { return a.second.id > b.second.id; });
    for (const auto& [m, r] : rows) {
      const int row = runs_->rowCount();
      runs_->insertRow(row);
      const auto& n = r.numbers;
      const QStringList cells{QString::fromStdString(r.startedAt).replace('T', ' ').left(19),
                              QString::fromStdString(m.name),
                              outcomeLabel(r.outcome),
                              fmt(n.durationSeconds, 1),
                              fmt(n.distanceMetres, 2),
                              fmt(n.minTtcSeconds, 1),
                              fmt(n.finalLateralErrorMetres, 3),
                              fmt(n.finalHeadingErrorDegrees, 1),
                              gripperCell(n)};
      // The run's last log lines (the step that ended it) on hover.
      const QStringList lines = QString::fromStdString(r.log).split('\n', Qt::SkipEmptyParts);
      const QString tail = lines.mid(std::max<qsizetype>(0, lines.size() - 6)).join('\n');
      for (int c = 0; c < cells.size(); ++c) {
        auto* item = new QTableWidgetItem(cells[c]);
        item->setToolTip(c == 1 ? cells[c] + QStringLiteral("\n\n") + tail : tail);
        runs_->setItem(row, c, item);
      }
    }
  } catch (const store::StoreError& e) {
    logLine(tr("past runs: %1").arg(e.what()));
  }
}

}  // namespace visnav::ui
