#include "teach_panel.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include "engine_bridge.h"
#include "status_colours.h"
#include "teach_thresholds_page.h"
#include "visnav/store/map_repository.h"
#include "visnav/teach/edge_rules.h"
#include "visnav/teach/teach_session.h"

namespace visnav::ui {

using store::EdgeType;
using store::NodeType;

namespace {

QString nodeTypeText(NodeType t) {
  switch (t) {
    case NodeType::Room:
      return TeachPanel::tr("room");
    case NodeType::Door:
      return TeachPanel::tr("door");
    case NodeType::Corridor:
      return TeachPanel::tr("corridor");
  }
  return {};
}

QString edgeTypeText(EdgeType t) {
  switch (t) {
    case EdgeType::Corridor:
      return TeachPanel::tr("corridor");
    case EdgeType::Door:
      return TeachPanel::tr("door");
    case EdgeType::OpenSpace:
      return TeachPanel::tr("open space");
  }
  return {};
}

QString number(double x, int decimals = 2) {
  return QString::number(x, 'f', decimals);
}

}  // namespace

TeachPanel::TeachPanel(EngineBridge& bridge, QSettings& settings, QWidget* parent)
    : QWidget(parent), bridge_(bridge), settings_(settings) {
  setObjectName("teachPanel");
  bridge_.setTeachThresholds(TeachThresholdsPage::load(settings_));
  try {
    db_.emplace(store::Database::open(bridge_.teachDatabasePath(), store::OpenMode::MustExist));
  } catch (const std::exception& e) {
    dbError_ = QString::fromUtf8(e.what());
  }
  capture_ = new QAction(tr("&Capture waypoint"), this);
  capture_->setObjectName("captureWaypointAction");
  capture_->setShortcut(QKeySequence(Qt::Key_C));
  capture_->setToolTip(tr("Capture a waypoint here (C)"));
  connect(capture_, &QAction::triggered, this, &TeachPanel::requestCapture);
  confirmTimer_ = new QTimer(this);
  confirmTimer_->setSingleShot(true);
  confirmTimer_->setInterval(kConfirmMs);
  connect(confirmTimer_, &QTimer::timeout, this, &TeachPanel::clearConfirmation);

  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  auto* left = new QVBoxLayout;
  left->addWidget(buildMapBox());
  left->addWidget(buildCaptureBox());
  left->addStretch(1);
  layout->addLayout(left, 3);
  layout->addWidget(buildQualityBox(), 6);
  auto* listBox = new QGroupBox(tr("Waypoints of the map"), this);
  auto* listLayout = new QVBoxLayout(listBox);
  list_ = new QListWidget(listBox);
  list_->setObjectName("teachWaypointList");
  list_->setFocusPolicy(Qt::NoFocus);
  listLayout->addWidget(list_);
  layout->addWidget(listBox, 2);

  reloadMaps();
  updateEdgeDefault();
  if (!db_) {
    setEnabled(false);
    result_->setText(tr("Teach mode is unavailable: %1").arg(dbError_));
  }
}

TeachPanel::~TeachPanel() = default;

TeachThresholdsPage* TeachPanel::thresholdsPage() {
  if (!thresholdsPage_) {
    thresholdsDialog_ = new QDialog(this);
    thresholdsDialog_->setObjectName("teachThresholdsDialog");
    thresholdsDialog_->setWindowTitle(tr("Waypoint quality thresholds"));
    auto* layout = new QVBoxLayout(thresholdsDialog_);
    thresholdsPage_ = new TeachThresholdsPage(settings_, thresholdsDialog_);
    layout->addWidget(thresholdsPage_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, thresholdsDialog_);
    connect(buttons, &QDialogButtonBox::rejected, thresholdsDialog_, &QDialog::close);
    layout->addWidget(buttons);
    connect(thresholdsPage_, &TeachThresholdsPage::thresholdsChanged, this,
            [this](const teach::QualityThresholds& t) { bridge_.setTeachThresholds(t); });
  }
  return thresholdsPage_;
}

void TeachPanel::showThresholds() {
  thresholdsPage();
  thresholdsDialog_->show();
  thresholdsDialog_->raise();
}

QWidget* TeachPanel::buildMapBox() {
  auto* box = new QGroupBox(tr("Map"), this);
  auto* form = new QFormLayout(box);
  maps_ = new QComboBox(box);
  maps_->setObjectName("teachMapBox");
  maps_->setToolTip(tr("The map to teach: new waypoints are added to it"));
  form->addRow(tr("Map"), maps_);
  auto* createRow = new QHBoxLayout;
  newMapName_ = new QLineEdit(box);
  newMapName_->setObjectName("teachNewMapName");
  newMapName_->setPlaceholderText(tr("name of a new map"));
  createMap_ = new QPushButton(tr("Create"), box);
  createMap_->setObjectName("teachCreateMap");
  createRow->addWidget(newMapName_, 1);
  createRow->addWidget(createMap_);
  form->addRow(tr("New"), createRow);
  continueFrom_ = new QComboBox(box);
  continueFrom_->setObjectName("teachContinueFrom");
  continueFrom_->setToolTip(
      tr("The first waypoint's edge starts here (continuing a map); (no edge) for a new start"));
  form->addRow(tr("Edge from"), continueFrom_);
  start_ = new QPushButton(tr("Start teaching"), box);
  start_->setObjectName("teachStartButton");
  state_ = new QLabel(tr("Not teaching"), box);
  auto* startRow = new QHBoxLayout;
  startRow->addWidget(start_);
  startRow->addWidget(state_, 1);
  form->addRow(startRow);
  connect(createMap_, &QPushButton::clicked, this, &TeachPanel::createMap);
  connect(newMapName_, &QLineEdit::returnPressed, this, &TeachPanel::createMap);
  connect(start_, &QPushButton::clicked, this, &TeachPanel::toggleTeaching);
  connect(maps_, &QComboBox::currentIndexChanged, this, [this] {
    if (!teachingMap_) reloadWaypoints();
  });
  return box;
}

QWidget* TeachPanel::buildCaptureBox() {
  auto* box = new QGroupBox(tr("Next waypoint"), this);
  auto* form = new QFormLayout(box);
  name_ = new QLineEdit(box);
  name_->setObjectName("teachWaypointName");
  form->addRow(tr("Name"), name_);
  nodeType_ = new QComboBox(box);
  nodeType_->setObjectName("teachNodeType");
  for (NodeType t : {NodeType::Corridor, NodeType::Door, NodeType::Room})
    nodeType_->addItem(nodeTypeText(t), int(t));
  form->addRow(tr("Node type"), nodeType_);
  edgeType_ = new QComboBox(box);
  edgeType_->setObjectName("teachEdgeType");
  edgeType_->addItem(QString(), -1);  // "automatic (...)", text set by updateEdgeDefault
  for (EdgeType t : {EdgeType::Corridor, EdgeType::Door, EdgeType::OpenSpace})
    edgeType_->addItem(edgeTypeText(t), int(t));
  edgeType_->setToolTip(
      tr("Type of the edge from the previous waypoint; automatic: door if "
         "either node is a door, corridor between corridor nodes, else open "
         "space"));
  form->addRow(tr("Edge type"), edgeType_);
  confirmWeak_ = new QCheckBox(tr("Ask before capturing a weak waypoint"), box);
  confirmWeak_->setObjectName("teachConfirmWeak");
  confirmWeak_->setChecked(true);
  form->addRow(confirmWeak_);
  captureButton_ = new QPushButton(tr("Capture waypoint (C)"), box);
  captureButton_->setObjectName("teachCaptureButton");
  captureButton_->setFocusPolicy(Qt::NoFocus);  // keys keep driving the robot
  QFont f = captureButton_->font();
  f.setBold(true);
  captureButton_->setFont(f);
  connect(captureButton_, &QPushButton::clicked, this, &TeachPanel::requestCapture);
  form->addRow(captureButton_);
  connect(nodeType_, &QComboBox::currentIndexChanged, this, &TeachPanel::updateEdgeDefault);
  return box;
}

QWidget* TeachPanel::buildQualityBox() {
  auto* box = new QGroupBox(tr("Waypoint quality (live)"), this);
  auto* v = new QVBoxLayout(box);
  quality_ = new QTableWidget(0, 6, box);
  quality_->setObjectName("teachQualityTable");
  quality_->setHorizontalHeaderLabels(
      {tr("Camera"), tr("Features"), tr("E_u"), tr("E_v"), tr("Spread"), tr("Shared")});
  quality_->verticalHeader()->hide();
  quality_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  quality_->setSelectionMode(QAbstractItemView::NoSelection);
  quality_->setFocusPolicy(Qt::NoFocus);
  quality_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  quality_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  quality_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  quality_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  quality_->setMaximumHeight(quality_->horizontalHeader()->sizeHint().height() +
                             3 * quality_->verticalHeader()->defaultSectionSize());
  quality_->setToolTip(
      tr("Features: count · E_u, E_v: entropy over 10 columns / rows (eq. 6.3, "
         "6.4; 1 = uniform) · Spread: variance relative to a uniform spread "
         "(eq. 6.6) · Shared: ratio-test matches with the previous waypoint"));
  v->addWidget(quality_);
  warning_ = new QLabel(box);
  warning_->setObjectName("teachWarnings");
  warning_->setWordWrap(true);
  warning_->setTextFormat(Qt::PlainText);
  v->addWidget(warning_);
  auto* thresholds = new QPushButton(tr("Thresholds…"), box);
  thresholds->setObjectName("teachThresholdsButton");
  thresholds->setToolTip(tr("When a waypoint counts as weak (saved)"));
  thresholds->setFocusPolicy(Qt::NoFocus);
  connect(thresholds, &QPushButton::clicked, this, &TeachPanel::showThresholds);
  v->addWidget(thresholds, 0, Qt::AlignRight);
  result_ = new QLabel(box);  // the last capture's outcome
  result_->setObjectName("teachResult");
  result_->setWordWrap(true);
  v->addWidget(result_);
  v->addStretch(1);
  return box;
}

void TeachPanel::reloadMaps(std::int64_t select) {
  if (!db_) return;
  const std::int64_t keep = select ? select : maps_->currentData().toLongLong();
  QSignalBlocker block(maps_);
  maps_->clear();
  try {
    for (const auto& m : store::MapRepository(*db_).listMaps())
      maps_->addItem(QString::fromStdString(m.name), qlonglong(m.id));
  } catch (const std::exception& e) {
    result_->setText(tr("Cannot read the maps: %1").arg(QString::fromUtf8(e.what())));
  }
  const int at = maps_->findData(qlonglong(keep));
  if (at >= 0) maps_->setCurrentIndex(at);
  block.unblock();
  reloadWaypoints();
}

void TeachPanel::reloadWaypoints() {
  if (!db_) return;
  const std::int64_t mapId = teachingMap_ ? teachingMap_ : maps_->currentData().toLongLong();
  list_->clear();
  const std::int64_t keepFrom = continueFrom_->currentData().toLongLong();
  continueFrom_->clear();
  continueFrom_->addItem(tr("(no edge)"), qlonglong(0));
  if (!mapId) return;
  try {
    store::MapRepository repo(*db_);
    const auto graph = repo.graph(mapId);
    for (const auto& n : graph.nodes) {
      QString edge;
      for (const auto& e : graph.edges)
        if (e.toNode == n.id) edge = tr("  ← %1").arg(edgeTypeText(e.type));
      auto* item =
          new QListWidgetItem(tr("%1 · %2 · %3%4")
                                  .arg(n.id)
                                  .arg(nodeTypeText(n.type), QString::fromStdString(n.name), edge),
                              list_);
      item->setData(Qt::UserRole, qlonglong(n.id));
      continueFrom_->addItem(QString::fromStdString(n.name), qlonglong(n.id));
    }
    list_->scrollToBottom();
    if (const int at = continueFrom_->findData(qlonglong(keepFrom)); at >= 0)
      continueFrom_->setCurrentIndex(at);
    if (name_->text().isEmpty() || name_->text().startsWith(tr("waypoint ")))
      name_->setText(tr("waypoint %1").arg(graph.nodes.size() + 1));
  } catch (const std::exception& e) {
    result_->setText(tr("Cannot read the map: %1").arg(QString::fromUtf8(e.what())));
  }
}

void TeachPanel::createMap() {
  if (!db_) return;
  const QString name = newMapName_->text().trimmed();
  if (name.isEmpty()) {
    result_->setText(tr("Type a name for the new map first."));
    return;
  }
  try {
    store::MapRepository repo(*db_);
    const auto id = repo.createMap(repo.freeMapName(name.toStdString()));
    newMapName_->clear();
    reloadMaps(id);
    result_->setText(tr("Map \"%1\" created.").arg(maps_->currentText()));
  } catch (const std::exception& e) {
    result_->setText(tr("Cannot create the map: %1").arg(QString::fromUtf8(e.what())));
  }
}

void TeachPanel::toggleTeaching() {
  if (teachingMap_) {
    bridge_.stopTeaching();
    teachingMap_ = 0;
    start_->setText(tr("Start teaching"));
    state_->setText(tr("Not teaching"));
    maps_->setEnabled(true);
    continueFrom_->setEnabled(true);
    clearConfirmation();
    return;
  }
  const std::int64_t mapId = maps_->currentData().toLongLong();
  if (!db_ || !mapId) {
    result_->setText(tr("Choose or create a map first."));
    return;
  }
  teach::TeachStart start;
  start.mapId = mapId;
  start.mapName = maps_->currentText().toStdString();
  if (const std::int64_t from = continueFrom_->currentData().toLongLong(); from > 0) {
    try {
      start.previous = teach::loadWaypoint(*db_, from);
    } catch (const std::exception& e) {
      result_->setText(
          tr("Cannot continue from that waypoint: %1").arg(QString::fromUtf8(e.what())));
      return;
    }
  }
  bridge_.startTeaching(std::move(start));
  teachingMap_ = mapId;
  start_->setText(tr("Stop teaching"));
  state_->setText(tr("Teaching \"%1\"").arg(maps_->currentText()));
  maps_->setEnabled(false);
  continueFrom_->setEnabled(false);
  status_.reset();  // the previous session's status is stale now
  updateEdgeDefault();
}

bool TeachPanel::awaitingConfirmation() const {
  return confirmTimer_->isActive();
}

void TeachPanel::clearConfirmation() {
  confirmTimer_->stop();
  if (status_) showQuality(*status_);
}

void TeachPanel::requestCapture() {
  if (!isEnabled()) return;
  if (!teachingMap_) {
    result_->setText(tr("Start teaching on a map first (Map → Start teaching)."));
    return;
  }
  const bool weak = status_ && status_->teaching && status_->live && status_->live->weak();
  if (weak && confirmWeak_->isChecked() && !awaitingConfirmation()) {
    confirmTimer_->start();
    warning_->setStyleSheet(status::badgeStyle(status::warning()));
    warning_->setText(tr("Weak waypoint — press C (or Capture) again within %1 s to capture "
                         "it anyway:\n%2")
                          .arg(kConfirmMs / 1000)
                          .arg(QString::fromStdString([&] {
                                 std::string all;
                                 for (const auto& w : status_->warnings) all += "• " + w + "\n";
                                 return all;
                               }())
                                   .trimmed()));
    return;
  }
  confirmTimer_->stop();
  teach::CaptureRequest r;
  r.nodeType = static_cast<NodeType>(nodeType_->currentData().toInt());
  r.name = name_->text().trimmed().toStdString();
  if (r.name.empty()) r.name = tr("waypoint %1").arg(list_->count() + 1).toStdString();
  if (const int e = edgeType_->currentData().toInt(); e >= 0) r.edgeType = static_cast<EdgeType>(e);
  bridge_.captureWaypoint(std::move(r));
  edgeType_->setCurrentIndex(0);  // a chosen edge type applies to this one edge
  result_->setStyleSheet({});
  result_->setText(tr("Capturing \"%1\"…").arg(name_->text()));
  showingPending_ = true;
  name_->clear();  // reloadWaypoints proposes the next "waypoint N"
}

void TeachPanel::updateEdgeDefault() {
  const auto to = static_cast<NodeType>(nodeType_->currentData().toInt());
  QString text;
  if (status_ && status_->teaching && status_->lastNodeType)
    text =
        tr("automatic (%1)").arg(edgeTypeText(teach::defaultEdgeType(*status_->lastNodeType, to)));
  else if (teachingMap_ && status_ && status_->teaching)
    text = tr("automatic (first waypoint: no edge)");
  else
    text = tr("automatic");
  if (edgeType_->itemText(0) != text) edgeType_->setItemText(0, text);
}

void TeachPanel::showTelemetry(const TelemetryPtr& t) {
  if (!t) return;
  const auto s = t->products.get<teach::TeachStatus>(teach::kTeachProductKey);
  if (!s || !teachingMap_ || s->mapId != teachingMap_) return;
  if (status_ && status_->revision == s->revision) return;
  status_ = *s;
  const bool newOutcome = s->lastCapture && s->lastCapture->requestId != lastOutcomeShown_;
  if (newOutcome) {
    lastOutcomeShown_ = s->lastCapture->requestId;
    const auto& o = *s->lastCapture;
    outcomeOk_ = o.ok;
    if (o.ok)
      outcomeText_ =
          tr("Captured \"%1\" (node %2%3), %4 ms features + %5 ms commit.")
              .arg(QString::fromStdString(o.name))
              .arg(o.nodeId)
              .arg(o.edgeType ? tr(", %1 edge").arg(edgeTypeText(*o.edgeType)) : QString())
              .arg(number(o.extractMs, 0), number(o.commitMs, 0));
    else
      outcomeText_ = tr("Not captured: %1").arg(QString::fromStdString(o.error));
    reloadWaypoints();
    if (o.ok) emit waypointCaptured(s->mapId, o.nodeId);
  }
  if (s->capturesPending > 0) {
    result_->setStyleSheet({});
    result_->setText(tr("Capturing… (%1 pending)").arg(s->capturesPending));
    showingPending_ = true;
  } else if (newOutcome || showingPending_) {
    result_->setStyleSheet(outcomeOk_ ? QString() : status::badgeStyle(status::fault()));
    result_->setText(outcomeText_);
    showingPending_ = false;
  }
  updateEdgeDefault();
  if (!awaitingConfirmation()) showQuality(*s);
}

void TeachPanel::showQuality(const teach::TeachStatus& s) {
  const auto* live = s.live ? &*s.live : nullptr;
  const int rows = live ? int(live->views.size()) : 0;
  quality_->setRowCount(rows);
  for (int i = 0; i < rows; ++i) {
    const auto& v = live->views[std::size_t(i)];
    const auto& c = v.criteria;
    const QStringList cells{
        QString::fromStdString(v.camera),
        QString::number(c.count),
        number(c.entropyU),
        number(c.entropyV),
        number(c.spreadU) + "/" + number(c.spreadV),
        v.sharedWithPrevious ? QString::number(*v.sharedWithPrevious) : tr("—")};
    for (int col = 0; col < cells.size(); ++col) {
      auto* item = quality_->item(i, col);
      if (!item) quality_->setItem(i, col, item = new QTableWidgetItem);
      item->setText(cells[col]);
      item->setForeground(v.warnings.empty() ? palette().text() : QBrush(status::warning()));
    }
  }
  if (!live) {
    warning_->setStyleSheet({});
    warning_->setText(s.teaching ? tr("Assessing the current views…") : QString());
  } else if (s.warnings.empty()) {
    warning_->setStyleSheet(status::badgeStyle(status::ok()));
    warning_->setText(tr("Good waypoint: enough features, well spread"));
  } else {
    warning_->setStyleSheet(status::badgeStyle(status::warning()));
    QStringList lines;
    for (const auto& w : s.warnings) lines << QString::fromStdString("• " + w);
    warning_->setText(tr("Weak waypoint:\n%1").arg(lines.join('\n')));
  }
}

}  // namespace visnav::ui
