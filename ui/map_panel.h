#pragma once
// The map dock of the operator window: a map chooser for the database's maps, the map view,
// the details pane and the undo history, and the edit actions (also in the window's Edit menu):
// undo (Ctrl+Z), redo (Ctrl+Shift+Z), rename (F2, the name field), node / edge type, an edge's
// failure policy (its context menu), add edge, delete (Del), fit. Every edit is one transaction in
// the database and is drawn after reading it back (MapDocument).
//
// Fed from outside: showTelemetry() for the robot's odometry pose; view()->setActivations(),
// setCurrentNode(), setPlannedPath() from localization and planning; reloadMap() when the teach
// writer has committed a waypoint.

#include <QWidget>
#include <cstdint>

#include "telemetry_ptr.h"

class QAction;
class QComboBox;
class QLineEdit;
class QMenu;
class QTabWidget;
class QUndoStack;
class QUndoView;

namespace visnav::store {
struct EdgeRecord;
}

namespace visnav::ui {

class MapDocument;
class MapNodeDetails;
class MapView;

class MapPanel : public QWidget {
  Q_OBJECT
 public:
  explicit MapPanel(QWidget* parent = nullptr);
  ~MapPanel() override;

  /// Open the database at `path` (its own connection) and show its first map by name (or the
  /// one chosen before). False with `error` naming the file when it cannot be opened.
  bool openDatabase(const QString& path, QString* error = nullptr);
  /// Show map `mapId` (it must be in the chooser).
  bool openMap(qint64 mapId);

  MapDocument& document() { return *doc_; }
  MapView* view() const { return view_; }
  MapNodeDetails* details() const { return details_; }
  QComboBox* mapChooser() const { return maps_; }
  QLineEdit* nameEdit() const { return name_; }
  QComboBox* typeChooser() const { return type_; }
  QUndoStack* undoStack() const;

  QAction* undoAction() const { return undo_; }
  QAction* redoAction() const { return redo_; }
  QAction* renameAction() const { return rename_; }
  QAction* deleteAction() const { return delete_; }
  QAction* addEdgeAction() const { return addEdge_; }
  QAction* fitAction() const { return fit_; }
  /// For the window's Edit menu, in order (nullptr: separator).
  QList<QAction*> editActions() const;
  /// Offer "Go here" / "Add to goal queue" in the node context menu (a mission console exists).
  void setMissionActionsEnabled(bool enabled) { missionActions_ = enabled; }

 public slots:
  /// The robot's odometry pose on the map.
  void showTelemetry(const TelemetryPtr& t);
  /// Re-read the maps and the shown map (e.g. after a waypoint was taught).
  void reloadMap();

 signals:
  /// A line for the status bar (edits done, refused, hints).
  void message(const QString& text, int timeoutMs);
  /// Context menu "Go here" (launch a mission to the node) / "Add to goal queue".
  void goHereRequested(qint64 nodeId, const QString& name);
  void queueHereRequested(qint64 nodeId, const QString& name);
  /// The operator says the robot stands at this node ("relocalize at node N").
  void relocalizeAtRequested(qint64 nodeId, const QString& name);

 private:
  void buildActions();
  void fillMapChooser(qint64 select);
  void graphChanged();
  void selectionChanged();
  void applyName();
  void applyType(int index);
  void deleteSelected();
  void showContextMenu(qint64 nodeId, qint64 edgeId, const QPoint& globalPos);
  /// "On failure" for an edge: replan, abort, retry n (asks n), wait s (asks s); undoable.
  void addFailurePolicyMenu(QMenu& menu, const store::EdgeRecord& edge);

  std::uint64_t localizationShown_ = 0;  ///< sequence of the last localization status drawn
  MapDocument* doc_ = nullptr;
  MapView* view_ = nullptr;
  MapNodeDetails* details_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  QUndoView* history_ = nullptr;
  QComboBox* maps_ = nullptr;
  QLineEdit* name_ = nullptr;
  QComboBox* type_ = nullptr;
  QAction *undo_ = nullptr, *redo_ = nullptr, *rename_ = nullptr, *delete_ = nullptr,
          *addEdge_ = nullptr, *fit_ = nullptr, *resetPosition_ = nullptr;
  bool filling_ = false;
  bool missionActions_ = false;
};

}  // namespace visnav::ui
