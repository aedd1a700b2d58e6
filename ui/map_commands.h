#pragma once
// The undoable edits of the map editor (QUndoCommand). Each redo()/undo() is one transaction
// on the document's connection followed by a reload of the graph; rows are referred to by id,
// and a deleted node or edge comes back with the same ids (store/row_snapshot.h), so the
// commands before and after it on the stack stay valid.

#include <QUndoCommand>
#include <cstdint>
#include <functional>
#include <optional>

#include "visnav/store/map_records.h"
#include "visnav/store/row_snapshot.h"

namespace visnav::store {
class Database;
}

namespace visnav::ui {

class MapDocument;

class MapCommand : public QUndoCommand {
 protected:
  MapCommand(MapDocument& doc, const QString& text);
  /// `write` in one transaction, then reload. A refused write marks the command obsolete (the
  /// stack drops it) and reports it through the document.
  void write(const std::function<void(store::Database&)>& write);

  MapDocument& doc_;
};

class RenameNodeCommand : public MapCommand {
 public:
  RenameNodeCommand(MapDocument& doc, const store::NodeRecord& node, const QString& name);
  void redo() override;
  void undo() override;

 private:
  std::int64_t node_;
  std::string before_, after_;
};

class SetNodeTypeCommand : public MapCommand {
 public:
  SetNodeTypeCommand(MapDocument& doc, const store::NodeRecord& node, store::NodeType type);
  void redo() override;
  void undo() override;

 private:
  std::int64_t node_;
  store::NodeType before_, after_;
};

class SetEdgeTypeCommand : public MapCommand {
 public:
  /// The behaviour set follows the type when it was the old type's teach default (an empty set
  /// stays empty: the planner derives it from the type); a set chosen otherwise stays.
  SetEdgeTypeCommand(MapDocument& doc, const store::EdgeRecord& edge, store::EdgeType type);
  void redo() override;
  void undo() override;

 private:
  std::int64_t edge_;
  store::EdgeType before_, after_;
  std::vector<std::string> behavioursBefore_, behavioursAfter_;
};

/// What the mission does when the edge's behaviours fail (retry n, wait s, replan, abort).
class SetFailurePolicyCommand : public MapCommand {
 public:
  SetFailurePolicyCommand(MapDocument& doc, const store::EdgeRecord& edge,
                          const store::FailurePolicy& policy);
  void redo() override;
  void undo() override;

 private:
  std::int64_t edge_;
  store::FailurePolicy before_, after_;
};

/// Moves where the node is drawn (its display position); the odometry pose is kept.
class MoveNodeCommand : public MapCommand {
 public:
  MoveNodeCommand(MapDocument& doc, const store::NodeRecord& node,
                  std::optional<store::DisplayPosition> position);
  void redo() override;
  void undo() override;

 private:
  std::int64_t node_;
  std::optional<store::DisplayPosition> before_, after_;
};

/// Deletes the node with its views, features and edges; undo puts every row back.
class DeleteNodeCommand : public MapCommand {
 public:
  DeleteNodeCommand(MapDocument& doc, const store::NodeRecord& node);
  void redo() override;
  void undo() override;

 private:
  std::int64_t node_;
  store::RowSnapshot snapshot_;
};

class AddEdgeCommand : public MapCommand {
 public:
  AddEdgeCommand(MapDocument& doc, const store::NodeRecord& from, const store::NodeRecord& to,
                 store::EdgeType type);
  void redo() override;
  void undo() override;
  std::int64_t edgeId() const { return edge_; }

 private:
  store::EdgeRecord record_;
  std::int64_t edge_ = 0;
  std::optional<store::RowSnapshot> removed_;  ///< after an undo: the row to put back on redo
};

class RemoveEdgeCommand : public MapCommand {
 public:
  RemoveEdgeCommand(MapDocument& doc, const store::EdgeRecord& edge);
  void redo() override;
  void undo() override;

 private:
  std::int64_t edge_;
  store::RowSnapshot snapshot_;
};

}  // namespace visnav::ui
