#pragma once
// The map being viewed and edited: its own connection to the operator database (the UI thread's;
// the teach writer has another), the loaded graph, and the undo stack of the edits. Every edit
// is a command (map_commands.h) that writes one transaction and then reloads the graph from the
// database, so what is drawn is always what is stored.
//
// An edit the database refuses (a node deleted by someone else, an id taken meanwhile) is
// reported with editFailed(); the undo history is then cleared, because older commands may
// refer to rows that are no longer what they were.

#include <QObject>
#include <QString>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "visnav/store/map_records.h"

class QUndoStack;

namespace visnav::store {
class Database;
}

namespace visnav::ui {

class MapDocument : public QObject {
  Q_OBJECT
 public:
  explicit MapDocument(QObject* parent = nullptr);
  ~MapDocument() override;

  /// Open the database at `path` (must exist); the error text names the file and the problem.
  bool openDatabase(const QString& path, QString* error = nullptr);
  bool hasDatabase() const { return db_ != nullptr; }
  store::Database& database() { return *db_; }
  QString databasePath() const;

  /// The maps of the database, by name (empty without a database).
  std::vector<store::MapRecord> maps() const;
  /// Show map `mapId` (0: none); clears the undo history.
  bool openMap(std::int64_t mapId, QString* error = nullptr);
  std::int64_t mapId() const { return graph_.map.id; }
  const store::MapGraph& graph() const { return graph_; }
  const store::NodeRecord* node(std::int64_t nodeId) const;
  const store::EdgeRecord* edge(std::int64_t edgeId) const;
  /// The edge from -> to, if any.
  const store::EdgeRecord* edgeBetween(std::int64_t from, std::int64_t to) const;

  QUndoStack* undoStack() const { return undo_.get(); }

  // Edits: each pushes one undoable command (one transaction).
  void renameNode(std::int64_t nodeId, const QString& name);
  void setNodeType(std::int64_t nodeId, store::NodeType type);
  void setEdgeType(std::int64_t edgeId, store::EdgeType type);
  /// Where the node is drawn; nullopt: back at its odometry pose.
  void moveNode(std::int64_t nodeId, std::optional<store::DisplayPosition> position);
  void deleteNode(std::int64_t nodeId);
  void addEdge(std::int64_t from, std::int64_t to, store::EdgeType type);
  void removeEdge(std::int64_t edgeId);
  void setFailurePolicy(std::int64_t edgeId, const store::FailurePolicy& policy);

 public slots:
  /// Read the graph again (after an edit, or when the teach writer committed a waypoint).
  void reload();

  /// For commands: report a refused edit and clear the history (after the command returns).
  void editRefused(const QString& what, const QString& why);

 signals:
  void graphChanged();
  void mapsChanged();
  void editFailed(const QString& message);

 private:
  std::unique_ptr<store::Database> db_;
  std::unique_ptr<QUndoStack> undo_;
  store::MapGraph graph_;
};

/// "Room", "Door", "Corridor" / "Corridor", "Door", "Open space" for the UI.
QString nodeTypeLabel(store::NodeType type);
QString edgeTypeLabel(store::EdgeType type);
/// "retry 3 times, then replan", "wait 10 s, then fail", "replan", "abort".
QString failurePolicyLabel(const store::FailurePolicy& policy);
/// A node's label: its name, or "#id" when it has none.
QString nodeLabel(const store::NodeRecord& node);

}  // namespace visnav::ui
