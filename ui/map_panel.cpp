#include "map_panel.h"

#include <functional>
#include <map>
#include <optional>

#include <QAction>
#include <QComboBox>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QSplitter>
#include <QTabWidget>
#include <QToolBar>
#include <QUndoStack>
#include <QUndoView>
#include <QVBoxLayout>

#include "map_document.h"
#include "map_node_details.h"
#include "map_view.h"
#include "visnav/navigation/localization_status.h"
#include "visnav/teach/edge_rules.h"

namespace visnav::ui {

using store::EdgeType;
using store::NodeType;

namespace {
constexpr NodeType kNodeTypes[] = {NodeType::Corridor, NodeType::Door, NodeType::Room};
constexpr EdgeType kEdgeTypes[] = {EdgeType::Corridor, EdgeType::Door, EdgeType::OpenSpace};
}  // namespace

MapPanel::MapPanel(QWidget* parent) : QWidget(parent), doc_(new MapDocument(this)) {
  setObjectName("mapPanel");
  view_ = new MapView(this);
  details_ = new MapNodeDetails(this);
  history_ = new QUndoView(doc_->undoStack(), this);
  history_->setObjectName("mapHistory");
  history_->setEmptyLabel(tr("<opened>"));
  buildActions();

  auto* bar = new QToolBar(this);
  bar->setObjectName("mapToolBar");
  bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
  bar->addWidget(new QLabel(tr("Map "), bar));
  maps_ = new QComboBox(bar);
  maps_->setObjectName("mapChooser");
  maps_->setMinimumContentsLength(12);
  maps_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  maps_->setToolTip(tr("The maps of the operator database"));
  bar->addWidget(maps_);
  bar->addAction(fit_);
  bar->addSeparator();
  bar->addAction(undo_);
  bar->addAction(redo_);
  bar->addSeparator();
  name_ = new QLineEdit(bar);
  name_->setObjectName("mapNodeName");
  name_->setPlaceholderText(tr("node name"));
  name_->setMaximumWidth(fontMetrics().horizontalAdvance('x') * 18);
  name_->setToolTip(tr("Name of the selected node (Enter renames, F2)"));
  bar->addWidget(name_);
  type_ = new QComboBox(bar);
  type_->setObjectName("mapItemType");
  type_->setToolTip(tr("Type of the selected node or edge"));
  bar->addWidget(type_);
  bar->addAction(addEdge_);
  bar->addAction(delete_);

  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(view_);
  tabs_ = new QTabWidget(split);
  tabs_->addTab(details_, tr("Details"));
  tabs_->addTab(history_, tr("History"));
  split->addWidget(tabs_);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  split->setChildrenCollapsible(false);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(bar);
  layout->addWidget(split, 1);

  connect(doc_, &MapDocument::graphChanged, this, &MapPanel::graphChanged);
  connect(doc_, &MapDocument::editFailed, this,
          [this](const QString& m) { emit message(m, 15000); });
  connect(maps_, &QComboBox::currentIndexChanged, this, [this](int i) {
    if (!filling_ && i >= 0) openMap(maps_->itemData(i).toLongLong());
  });
  connect(view_, &MapView::nodeSelected, this, &MapPanel::selectionChanged);
  connect(view_, &MapView::edgeSelected, this, &MapPanel::selectionChanged);
  connect(view_, &MapView::selectionCleared, this, &MapPanel::selectionChanged);
  connect(view_, &MapView::nodeMoveRequested, this,
          [this](qint64 id, store::DisplayPosition p) { doc_->moveNode(id, p); });
  connect(view_, &MapView::edgeRequested, this, [this](qint64 from, qint64 to) {
    const auto* a = doc_->node(from);
    const auto* b = doc_->node(to);
    if (a && b) doc_->addEdge(from, to, teach::defaultEdgeType(a->type, b->type));
  });
  connect(view_, &MapView::renameRequested, this, [this](qint64 id) {
    view_->selectNode(id);
    rename_->trigger();
  });
  connect(view_, &MapView::contextMenuRequested, this, &MapPanel::showContextMenu);
  connect(name_, &QLineEdit::returnPressed, this, &MapPanel::applyName);
  connect(type_, &QComboBox::activated, this, &MapPanel::applyType);
  selectionChanged();
}

MapPanel::~MapPanel() = default;

QUndoStack* MapPanel::undoStack() const {
  return doc_->undoStack();
}

void MapPanel::buildActions() {
  undo_ = doc_->undoStack()->createUndoAction(this, tr("&Undo"));
  undo_->setObjectName("mapUndo");
  undo_->setShortcut(QKeySequence::Undo);
  redo_ = doc_->undoStack()->createRedoAction(this, tr("&Redo"));
  redo_->setObjectName("mapRedo");
  redo_->setShortcuts({QKeySequence(tr("Ctrl+Shift+Z")), QKeySequence(tr("Ctrl+Y"))});
  rename_ = new QAction(tr("Re&name node"), this);
  rename_->setShortcut(QKeySequence(Qt::Key_F2));
  connect(rename_, &QAction::triggered, this, [this] {
    if (!view_->selectedNode()) return;
    name_->setFocus(Qt::ShortcutFocusReason);
    name_->selectAll();
  });
  addEdge_ = new QAction(tr("Add &edge"), this);
  addEdge_->setToolTip(tr("Add an edge from the selected node: then click the node it leads to"));
  connect(addEdge_, &QAction::triggered, this, [this] {
    if (!view_->selectedNode()) return;
    view_->beginEdgeFrom(view_->selectedNode());
    emit message(tr("Click the node the new edge leads to (Esc cancels)."), 8000);
  });
  delete_ = new QAction(tr("&Delete"), this);
  delete_->setShortcut(QKeySequence::Delete);
  delete_->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  delete_->setToolTip(tr("Delete the selected node (with its views and edges) or edge (Del)"));
  connect(delete_, &QAction::triggered, this, &MapPanel::deleteSelected);
  fit_ = new QAction(tr("&Fit map"), this);
  fit_->setToolTip(tr("Zoom and pan so that the whole map is in view"));
  connect(fit_, &QAction::triggered, view_, &MapView::fitToMap);
  resetPosition_ = new QAction(tr("Put back at its &odometry"), this);
  connect(resetPosition_, &QAction::triggered, this, [this] {
    if (view_->selectedNode()) doc_->moveNode(view_->selectedNode(), std::nullopt);
  });
  addAction(delete_);  // its shortcut works while the focus is in the panel
  addAction(rename_);
}

QList<QAction*> MapPanel::editActions() const {
  return {undo_, redo_, nullptr, rename_, addEdge_, delete_, resetPosition_, nullptr, fit_};
}

bool MapPanel::openDatabase(const QString& path, QString* error) {
  QString why;
  if (!doc_->openDatabase(path, &why)) {
    if (error) *error = why;
    view_->setGraph({});
    details_->clear();
    filling_ = true;
    maps_->clear();
    filling_ = false;
    emit message(tr("Map view: %1").arg(why), 15000);
    return false;
  }
  fillMapChooser(0);
  return true;
}

void MapPanel::fillMapChooser(qint64 select) {
  filling_ = true;
  maps_->clear();
  const auto maps = doc_->maps();
  for (const auto& m : maps) maps_->addItem(QString::fromStdString(m.name), qint64(m.id));
  filling_ = false;
  maps_->setEnabled(!maps.empty());
  int index = maps_->findData(select ? select : doc_->mapId());
  if (index < 0) index = maps.empty() ? -1 : 0;
  if (index >= 0) {
    maps_->setCurrentIndex(index);
    if (maps_->itemData(index).toLongLong() != doc_->mapId())
      openMap(maps_->itemData(index).toLongLong());
  } else {
    doc_->openMap(0);
  }
}

bool MapPanel::openMap(qint64 mapId) {
  QString error;
  const bool ok = doc_->openMap(mapId, &error);
  if (!ok) emit message(tr("Map view: %1").arg(error), 15000);
  filling_ = true;
  if (const int i = maps_->findData(mapId); i >= 0) maps_->setCurrentIndex(i);
  filling_ = false;
  return ok;
}

void MapPanel::reloadMap() {
  if (!doc_->hasDatabase()) return;
  fillMapChooser(doc_->mapId());
  doc_->reload();
}

void MapPanel::showTelemetry(const TelemetryPtr& t) {
  if (!t) return;
  view_->setRobotPose(t->odometry.pose);
  // Topological localization, when a task runs it (a mission): the current node and the
  // candidates' activations (fig. 3.3 b-d). Node ids are unique across maps, so a status about
  // another map highlights nothing here.
  const auto loc = t->products.get<navigation::LocalizationStatus>("localization");
  if (!loc || loc->sequence == localizationShown_) return;
  localizationShown_ = loc->sequence;
  view_->setCurrentNode(loc->state == navigation::LocalizationState::AtNode ? loc->node : 0);
  std::map<std::int64_t, double> activations;
  for (const auto& a : loc->candidates) activations[a.nodeId] = a.similarity;
  view_->setActivations(activations);
}

void MapPanel::graphChanged() {
  view_->setGraph(doc_->graph());
  selectionChanged();  // the selected node's record or views may have changed
}

void MapPanel::selectionChanged() {
  const auto* node = doc_->node(view_->selectedNode());
  const auto* edge = doc_->edge(view_->selectedEdge());
  name_->setEnabled(node != nullptr);
  name_->setText(node ? QString::fromStdString(node->name) : QString());
  type_->clear();
  if (node) {
    for (const auto t : kNodeTypes) type_->addItem(nodeTypeLabel(t), int(t));
    type_->setCurrentIndex(type_->findData(int(node->type)));
    details_->showNode(doc_->database(), *node);
  } else if (edge) {
    for (const auto t : kEdgeTypes) type_->addItem(edgeTypeLabel(t), int(t));
    type_->setCurrentIndex(type_->findData(int(edge->type)));
    const auto* a = doc_->node(edge->fromNode);
    const auto* b = doc_->node(edge->toNode);
    details_->showEdge(*edge, a ? nodeLabel(*a) : QString::number(edge->fromNode),
                       b ? nodeLabel(*b) : QString::number(edge->toNode));
  } else {
    details_->clear();
  }
  type_->setEnabled(node || edge);
  rename_->setEnabled(node != nullptr);
  addEdge_->setEnabled(node != nullptr);
  resetPosition_->setEnabled(node && node->display);
  delete_->setEnabled(node || edge);
}

void MapPanel::applyName() {
  if (const auto id = view_->selectedNode()) doc_->renameNode(id, name_->text().trimmed());
  view_->setFocus();
}

void MapPanel::applyType(int index) {
  if (index < 0) return;
  const int value = type_->itemData(index).toInt();
  if (const auto n = view_->selectedNode()) {
    doc_->setNodeType(n, NodeType(value));
  } else if (const auto e = view_->selectedEdge()) {
    doc_->setEdgeType(e, EdgeType(value));
  }
}

void MapPanel::deleteSelected() {
  if (const auto n = view_->selectedNode()) {
    const auto* node = doc_->node(n);
    const QString label = node ? nodeLabel(*node) : QString::number(n);
    doc_->deleteNode(n);
    if (!doc_->node(n))
      emit message(tr("Deleted node %1 with its views and edges (Ctrl+Z undoes).").arg(label),
                   8000);
  } else if (const auto e = view_->selectedEdge()) {
    doc_->removeEdge(e);
  }
}

void MapPanel::addFailurePolicyMenu(QMenu& menu, const store::EdgeRecord& edge) {
  using K = store::FailurePolicy::Kind;
  auto* m = menu.addMenu(tr("On &failure"));
  m->setObjectName("mapFailurePolicyMenu");
  const auto id = edge.id;
  const auto current = edge.failurePolicy;
  auto item = [&](const QString& text, K kind,
                  std::function<std::optional<store::FailurePolicy>()> ask) {
    auto* a = m->addAction(text, this, [this, id, ask] {
      if (const auto p = ask()) doc_->setFailurePolicy(id, *p);
    });
    a->setCheckable(true);
    a->setChecked(current.kind == kind);
  };
  const auto policy = [](K kind, int retries = 0, double waitSeconds = 0.0) {
    store::FailurePolicy p;
    p.kind = kind;
    p.retries = retries;
    p.waitSeconds = waitSeconds;
    return std::optional(p);
  };
  item(tr("&Replan around the edge"), K::Replan, [=] { return policy(K::Replan); });
  item(tr("&Abort the mission"), K::Abort, [=] { return policy(K::Abort); });
  item(tr("Re&try…"), K::Retry, [=, this]() -> std::optional<store::FailurePolicy> {
    bool ok = false;
    const int n =
        QInputDialog::getInt(this, tr("Retry the edge"), tr("Attempts again before replanning:"),
                             current.kind == K::Retry ? current.retries : 2, 0, 20, 1, &ok);
    return ok ? policy(K::Retry, n) : std::nullopt;
  });
  item(tr("&Wait…"), K::Wait, [=, this]() -> std::optional<store::FailurePolicy> {
    bool ok = false;
    const double s = QInputDialog::getDouble(
        this, tr("Wait for the way to clear"), tr("Seconds to wait before trying once more:"),
        current.kind == K::Wait ? current.waitSeconds : 10.0, 0.0, 600.0, 1, &ok);
    return ok ? policy(K::Wait, 0, s) : std::nullopt;
  });
}

void MapPanel::showContextMenu(qint64 nodeId, qint64 edgeId, const QPoint& globalPos) {
  QMenu menu(this);
  if (nodeId) {
    if (missionActions_) {
      const auto* n = doc_->node(nodeId);
      const QString name =
          n ? QStringLiteral("node %1 '%2'").arg(nodeId).arg(QString::fromStdString(n->name))
            : QStringLiteral("node %1").arg(nodeId);
      menu.addAction(tr("&Go here"), this,
                     [this, nodeId, name] { emit goHereRequested(nodeId, name); })
          ->setObjectName("mapGoHere");
      menu.addAction(tr("Add to goal &queue"), this,
                     [this, nodeId, name] { emit queueHereRequested(nodeId, name); });
      menu.addAction(tr("The robot is &here (relocalize)"), this,
                     [this, nodeId, name] { emit relocalizeAtRequested(nodeId, name); })
          ->setObjectName("mapRelocalizeAt");
      menu.addSeparator();
    }
    menu.addAction(rename_);
    auto* types = menu.addMenu(tr("Node &type"));
    const auto* node = doc_->node(nodeId);
    for (const auto t : kNodeTypes) {
      auto* a = types->addAction(nodeTypeLabel(t), this,
                                 [this, nodeId, t] { doc_->setNodeType(nodeId, t); });
      a->setCheckable(true);
      a->setChecked(node && node->type == t);
    }
    menu.addAction(addEdge_);
    menu.addAction(resetPosition_);
    menu.addSeparator();
    menu.addAction(delete_);
  } else if (edgeId) {
    auto* types = menu.addMenu(tr("Edge &type"));
    const auto* edge = doc_->edge(edgeId);
    for (const auto t : kEdgeTypes) {
      auto* a = types->addAction(edgeTypeLabel(t), this,
                                 [this, edgeId, t] { doc_->setEdgeType(edgeId, t); });
      a->setCheckable(true);
      a->setChecked(edge && edge->type == t);
    }
    if (edge) addFailurePolicyMenu(menu, *edge);
    menu.addSeparator();
    menu.addAction(delete_);
  } else {
    menu.addAction(fit_);
  }
  menu.exec(globalPos);
}

}  // namespace visnav::ui
