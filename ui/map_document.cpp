#include "map_document.h"

#include <QTimer>
#include <QUndoStack>
#include <algorithm>

#include "map_commands.h"
#include "visnav/store/database.h"
#include "visnav/store/map_repository.h"

namespace visnav::ui {

MapDocument::MapDocument(QObject* parent)
    : QObject(parent), undo_(std::make_unique<QUndoStack>()) {}

MapDocument::~MapDocument() {
  undo_.reset();  // commands go before the connection they write through
}

bool MapDocument::openDatabase(const QString& path, QString* error) {
  try {
    auto db = store::Database::open(path.toStdString(), store::OpenMode::MustExist);
    undo_->clear();
    graph_ = {};
    db_ = std::make_unique<store::Database>(std::move(db));
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
  emit mapsChanged();
  emit graphChanged();
  return true;
}

QString MapDocument::databasePath() const {
  return db_ ? QString::fromStdString(db_->path().string()) : QString();
}

std::vector<store::MapRecord> MapDocument::maps() const {
  if (!db_) return {};
  return store::MapRepository(*db_).listMaps();
}

bool MapDocument::openMap(std::int64_t mapId, QString* error) {
  undo_->clear();
  try {
    graph_ = (db_ && mapId) ? store::MapRepository(*db_).graph(mapId) : store::MapGraph{};
  } catch (const std::exception& e) {
    graph_ = {};
    if (error) *error = QString::fromUtf8(e.what());
    emit graphChanged();
    return false;
  }
  emit graphChanged();
  return true;
}

void MapDocument::reload() {
  if (!db_ || !graph_.map.id) return;
  try {
    graph_ = store::MapRepository(*db_).graph(graph_.map.id);
  } catch (const std::exception& e) {  // the map was deleted meanwhile
    graph_ = {};
    undo_->clear();
    emit editFailed(tr("The map can no longer be read: %1").arg(QString::fromUtf8(e.what())));
  }
  emit graphChanged();
}

const store::NodeRecord* MapDocument::node(std::int64_t nodeId) const {
  const auto it = std::find_if(graph_.nodes.begin(), graph_.nodes.end(),
                               [&](const auto& n) { return n.id == nodeId; });
  return it == graph_.nodes.end() ? nullptr : &*it;
}

const store::EdgeRecord* MapDocument::edge(std::int64_t edgeId) const {
  const auto it = std::find_if(graph_.edges.begin(), graph_.edges.end(),
                               [&](const auto& e) { return e.id == edgeId; });
  return it == graph_.edges.end() ? nullptr : &*it;
}

const store::EdgeRecord* MapDocument::edgeBetween(std::int64_t from, std::int64_t to) const {
  const auto it = std::find_if(graph_.edges.begin(), graph_.edges.end(),
                               [&](const auto& e) { return e.fromNode == from && e.toNode == to; });
  return it == graph_.edges.end() ? nullptr : &*it;
}

void MapDocument::editRefused(const QString& what, const QString& why) {
  emit editFailed(tr("%1 failed: %2\nThe undo history was cleared.").arg(what, why));
  // Not from inside the stack's undo()/redo(): clear once the command has returned.
  QTimer::singleShot(0, this, [this] {
    undo_->clear();
    reload();
  });
}

void MapDocument::renameNode(std::int64_t nodeId, const QString& name) {
  if (const auto* n = node(nodeId); n && QString::fromStdString(n->name) != name)
    undo_->push(new RenameNodeCommand(*this, *n, name));
}

void MapDocument::setNodeType(std::int64_t nodeId, store::NodeType type) {
  if (const auto* n = node(nodeId); n && n->type != type)
    undo_->push(new SetNodeTypeCommand(*this, *n, type));
}

void MapDocument::setEdgeType(std::int64_t edgeId, store::EdgeType type) {
  if (const auto* e = edge(edgeId); e && e->type != type)
    undo_->push(new SetEdgeTypeCommand(*this, *e, type));
}

void MapDocument::moveNode(std::int64_t nodeId, std::optional<store::DisplayPosition> position) {
  if (const auto* n = node(nodeId); n && n->display != position)
    undo_->push(new MoveNodeCommand(*this, *n, position));
}

void MapDocument::deleteNode(std::int64_t nodeId) {
  if (const auto* n = node(nodeId)) undo_->push(new DeleteNodeCommand(*this, *n));
}

void MapDocument::addEdge(std::int64_t from, std::int64_t to, store::EdgeType type) {
  const auto* a = node(from);
  const auto* b = node(to);
  if (!a || !b || from == to) return;
  if (edgeBetween(from, to)) {
    emit editFailed(tr("There is an edge from %1 to %2 already (one per direction).")
                        .arg(nodeLabel(*a), nodeLabel(*b)));
    return;
  }
  undo_->push(new AddEdgeCommand(*this, *a, *b, type));
}

void MapDocument::removeEdge(std::int64_t edgeId) {
  if (const auto* e = edge(edgeId)) undo_->push(new RemoveEdgeCommand(*this, *e));
}

void MapDocument::setFailurePolicy(std::int64_t edgeId, const store::FailurePolicy& policy) {
  if (const auto* e = edge(edgeId); e && e->failurePolicy != policy)
    undo_->push(new SetFailurePolicyCommand(*this, *e, policy));
}

QString nodeTypeLabel(store::NodeType type) {
  switch (type) {
    case store::NodeType::Room:
      return MapDocument::tr("Room");
    case store::NodeType::Door:
      return MapDocument::tr("Door");
    case store::NodeType::Corridor:
      break;
  }
  return MapDocument::tr("Corridor");
}

QString edgeTypeLabel(store::EdgeType type) {
  switch (type) {
    case store::EdgeType::Door:
      return MapDocument::tr("Door");
    case store::EdgeType::OpenSpace:
      return MapDocument::tr("Open space");
    case store::EdgeType::Corridor:
      break;
  }
  return MapDocument::tr("Corridor");
}

QString failurePolicyLabel(const store::FailurePolicy& policy) {
  using K = store::FailurePolicy::Kind;
  switch (policy.kind) {
    case K::Retry:
      return policy.retries == 1
                 ? MapDocument::tr("retry once, then replan")
                 : MapDocument::tr("retry %1 times, then replan").arg(policy.retries);
    case K::Wait:
      return MapDocument::tr("wait %1 s and try again, then fail").arg(policy.waitSeconds);
    case K::Abort:
      return MapDocument::tr("abort the mission");
    case K::Replan:
      break;
  }
  return MapDocument::tr("replan around the edge");
}

QString nodeLabel(const store::NodeRecord& node) {
  return node.name.empty() ? QStringLiteral("#%1").arg(node.id) : QString::fromStdString(node.name);
}

}  // namespace visnav::ui
