#include "map_commands.h"

#include "map_document.h"
#include "visnav/store/database.h"
#include "visnav/store/map_repository.h"
#include "visnav/teach/edge_rules.h"

namespace visnav::ui {

using store::Database;
using store::MapRepository;

MapCommand::MapCommand(MapDocument& doc, const QString& text) : doc_(doc) {
  setText(text);
}

void MapCommand::write(const std::function<void(Database&)>& write) {
  try {
    auto tx = doc_.database().beginTransaction();
    write(doc_.database());
    tx.commit();
  } catch (const std::exception& e) {
    setObsolete(true);
    doc_.editRefused(text(), QString::fromUtf8(e.what()));
  }
  doc_.reload();
}

RenameNodeCommand::RenameNodeCommand(MapDocument& doc, const store::NodeRecord& node,
                                     const QString& name)
    : MapCommand(doc, QObject::tr("Rename %1 to \"%2\"").arg(nodeLabel(node), name)),
      node_(node.id),
      before_(node.name),
      after_(name.toStdString()) {}

void RenameNodeCommand::redo() {
  write([&](Database& db) { MapRepository(db).renameNode(node_, after_); });
}
void RenameNodeCommand::undo() {
  write([&](Database& db) { MapRepository(db).renameNode(node_, before_); });
}

SetNodeTypeCommand::SetNodeTypeCommand(MapDocument& doc, const store::NodeRecord& node,
                                       store::NodeType type)
    : MapCommand(doc, QObject::tr("Make %1 a %2").arg(nodeLabel(node), nodeTypeLabel(type))),
      node_(node.id),
      before_(node.type),
      after_(type) {}

void SetNodeTypeCommand::redo() {
  write([&](Database& db) { MapRepository(db).setNodeType(node_, after_); });
}
void SetNodeTypeCommand::undo() {
  write([&](Database& db) { MapRepository(db).setNodeType(node_, before_); });
}

SetEdgeTypeCommand::SetEdgeTypeCommand(MapDocument& doc, const store::EdgeRecord& edge,
                                       store::EdgeType type)
    : MapCommand(doc, QObject::tr("Make edge %1→%2 %3")
                          .arg(edge.fromNode)
                          .arg(edge.toNode)
                          .arg(edgeTypeLabel(type).toLower())),
      edge_(edge.id),
      before_(edge.type),
      after_(type),
      behavioursBefore_(edge.behaviours),
      behavioursAfter_(edge.behaviours == teach::defaultBehaviours(edge.type)
                           ? teach::defaultBehaviours(type)
                           : edge.behaviours) {}

void SetEdgeTypeCommand::redo() {
  write([&](Database& db) {
    MapRepository(db).setEdgeType(edge_, after_);
    MapRepository(db).setEdgeBehaviours(edge_, behavioursAfter_);
  });
}
void SetEdgeTypeCommand::undo() {
  write([&](Database& db) {
    MapRepository(db).setEdgeType(edge_, before_);
    MapRepository(db).setEdgeBehaviours(edge_, behavioursBefore_);
  });
}

SetFailurePolicyCommand::SetFailurePolicyCommand(MapDocument& doc, const store::EdgeRecord& edge,
                                                 const store::FailurePolicy& policy)
    : MapCommand(doc, QObject::tr("Edge %1→%2: on failure %3")
                          .arg(edge.fromNode)
                          .arg(edge.toNode)
                          .arg(failurePolicyLabel(policy))),
      edge_(edge.id),
      before_(edge.failurePolicy),
      after_(policy) {}

void SetFailurePolicyCommand::redo() {
  write([&](Database& db) { MapRepository(db).setFailurePolicy(edge_, after_); });
}
void SetFailurePolicyCommand::undo() {
  write([&](Database& db) { MapRepository(db).setFailurePolicy(edge_, before_); });
}

MoveNodeCommand::MoveNodeCommand(MapDocument& doc, const store::NodeRecord& node,
                                 std::optional<store::DisplayPosition> position)
    : MapCommand(doc, position ? QObject::tr("Move %1").arg(nodeLabel(node))
                               : QObject::tr("Put %1 back at its odometry").arg(nodeLabel(node))),
      node_(node.id),
      before_(node.display),
      after_(position) {}

void MoveNodeCommand::redo() {
  write([&](Database& db) { MapRepository(db).setDisplayPosition(node_, after_); });
}
void MoveNodeCommand::undo() {
  write([&](Database& db) { MapRepository(db).setDisplayPosition(node_, before_); });
}

DeleteNodeCommand::DeleteNodeCommand(MapDocument& doc, const store::NodeRecord& node)
    : MapCommand(doc, QObject::tr("Delete %1").arg(nodeLabel(node))), node_(node.id) {}

void DeleteNodeCommand::redo() {
  write([&](Database& db) {
    snapshot_ = store::snapshotNode(db, node_);  // in the same transaction as the delete
    MapRepository(db).deleteNode(node_);
  });
}
void DeleteNodeCommand::undo() {
  write([&](Database& db) { store::restoreRows(db, snapshot_); });
}

AddEdgeCommand::AddEdgeCommand(MapDocument& doc, const store::NodeRecord& from,
                               const store::NodeRecord& to, store::EdgeType type)
    : MapCommand(doc, QObject::tr("Add %1 edge %2→%3")
                          .arg(edgeTypeLabel(type).toLower(), nodeLabel(from), nodeLabel(to))) {
  record_.mapId = from.mapId;
  record_.fromNode = from.id;
  record_.toNode = to.id;
  record_.type = type;
}

void AddEdgeCommand::redo() {
  write([&](Database& db) {
    if (removed_) {
      store::restoreRows(db, *removed_);  // the same id as the first time
    } else {
      edge_ = MapRepository(db).addEdge(record_);
    }
  });
}
void AddEdgeCommand::undo() {
  write([&](Database& db) {
    removed_ = store::snapshotEdge(db, edge_);
    MapRepository(db).removeEdge(edge_);
  });
}

RemoveEdgeCommand::RemoveEdgeCommand(MapDocument& doc, const store::EdgeRecord& edge)
    : MapCommand(doc, QObject::tr("Remove edge %1→%2").arg(edge.fromNode).arg(edge.toNode)),
      edge_(edge.id) {}

void RemoveEdgeCommand::redo() {
  write([&](Database& db) {
    snapshot_ = store::snapshotEdge(db, edge_);
    MapRepository(db).removeEdge(edge_);
  });
}
void RemoveEdgeCommand::undo() {
  write([&](Database& db) { store::restoreRows(db, snapshot_); });
}

}  // namespace visnav::ui
