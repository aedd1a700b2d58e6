#pragma once
// The topological map drawn top-down from the nodes' odometry poses (no tiles), in the thesis
// frame of docs/frames.md: the floor is x-z, seen from above with z up the screen and x to the
// LEFT (y, up, points out of the screen). A metric grid and a scale bar give the size.
//
// Drawn: nodes by type (corridor: circle, door: diamond, room: square) with their names, damaged
// nodes crossed out in red; directed edges by type (corridor: solid, door: dashed, open space:
// dotted) with arrowheads; the planned path; the current node (ring); the activation of each
// candidate node (a bar beside it, filled dot when at or above the recognition threshold, as in
// thesis fig. 3.3 b-d); the robot's odometry pose. Localization and planning feed these through
// the setters; the view never reads the engine.
//
// Mouse: wheel zooms about the cursor, dragging the background pans, clicking selects a node or
// an edge, dragging a node moves it (nodeMoveRequested: the editor stores a display position),
// double-click renames, right-click asks for a context menu. Esc cancels "add edge".

#include <QWidget>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "visnav/geometry/robot_pose.h"
#include "visnav/store/map_records.h"

namespace visnav::ui {

class MapView : public QWidget {
  Q_OBJECT
 public:
  static constexpr double kDefaultThreshold = 0.2;  ///< recognised at >= 20 % (sec. 3.1)

  explicit MapView(QWidget* parent = nullptr);

  /// The map to draw. The first graph of a map is fitted into the view; a reload of the same map
  /// keeps zoom and pan.
  void setGraph(const store::MapGraph& graph);

  // Fed by localization, planning and telemetry.
  /// The robot's odometry pose (thesis frame); nullopt hides it.
  void setRobotPose(const std::optional<geometry::RobotPose>& pose);
  /// The node localization reports the robot at; 0: none (on an edge, or lost).
  void setCurrentNode(std::int64_t nodeId);
  /// Similarity (share of the current view's features matched, 0..1) of each candidate node;
  /// nodes not in the map are ignored, an empty map clears the bars.
  void setActivations(const std::map<std::int64_t, double>& activations);
  /// Activation at which a node counts as recognised (filled dot, green bar).
  void setRecognitionThreshold(double threshold);
  /// The planned path as node ids, start first; empty clears it.
  void setPlannedPath(const std::vector<std::int64_t>& nodeIds);
  /// Editing off: no node dragging and no edge drawing (the mouse still selects).
  void setEditable(bool editable);

  std::int64_t currentNode() const { return currentNode_; }
  const std::map<std::int64_t, double>& activations() const { return activations_; }
  const std::vector<std::int64_t>& plannedPath() const { return path_; }
  const std::optional<geometry::RobotPose>& robotPose() const { return robot_; }

  std::int64_t selectedNode() const { return selectedNode_; }
  std::int64_t selectedEdge() const { return selectedEdge_; }
  void selectNode(std::int64_t nodeId);
  void selectEdge(std::int64_t edgeId);
  void clearSelection();

  /// Next click on another node asks for an edge from `nodeId` to it (edgeRequested).
  void beginEdgeFrom(std::int64_t nodeId);
  bool addingEdge() const { return edgeFrom_ != 0; }
  void cancelEdge();

  /// Zoom and pan so that every node (and the robot) is in view.
  void fitToMap();
  double pixelsPerMetre() const { return scale_; }
  /// Widget coordinates of a floor point [x, z] and back.
  QPointF toWidget(double x, double z) const;
  store::DisplayPosition toFloor(const QPointF& widget) const;
  /// Where a node is drawn (its display position, else its odometry), widget coordinates.
  QPointF nodeCentre(std::int64_t nodeId) const;
  /// The node / edge under a widget point, 0 for none.
  std::int64_t nodeAt(const QPointF& widget) const;
  std::int64_t edgeAt(const QPointF& widget) const;

  /// The floor point a node is drawn at.
  static store::DisplayPosition drawnPosition(const store::NodeRecord& node);

  QSize sizeHint() const override { return {640, 480}; }
  QSize minimumSizeHint() const override { return {200, 150}; }

 signals:
  void nodeSelected(qint64 nodeId);
  void edgeSelected(qint64 edgeId);
  void selectionCleared();
  void nodeMoveRequested(qint64 nodeId, visnav::store::DisplayPosition position);
  void edgeRequested(qint64 fromNode, qint64 toNode);
  void renameRequested(qint64 nodeId);
  void contextMenuRequested(qint64 nodeId, qint64 edgeId, QPoint globalPos);

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void contextMenuEvent(QContextMenuEvent* event) override;
  /// Until the operator zooms or pans, the fit follows the widget's size (the dock may be
  /// hidden in a tab when the map is first set).
  void resizeEvent(QResizeEvent* event) override;

 private:
  const store::NodeRecord* findNode(std::int64_t nodeId) const;
  /// Floor position a node is drawn at now (a node being dragged follows the mouse).
  store::DisplayPosition floorOf(const store::NodeRecord& node) const;
  /// The segment an edge is drawn on, widget coordinates, ends trimmed to the node symbols.
  std::pair<QPointF, QPointF> edgeSegment(const store::EdgeRecord& edge) const;
  void zoomAbout(const QPointF& widget, double factor);

  store::MapGraph graph_;
  std::optional<geometry::RobotPose> robot_;
  std::int64_t currentNode_ = 0;
  std::map<std::int64_t, double> activations_;
  double threshold_ = kDefaultThreshold;
  std::vector<std::int64_t> path_;
  bool editable_ = true;

  std::int64_t selectedNode_ = 0, selectedEdge_ = 0;
  std::int64_t edgeFrom_ = 0;
  QPointF mouse_;

  // Press/drag state.
  std::int64_t pressedNode_ = 0;
  QPointF pressAt_;
  bool dragging_ = false, panning_ = false;
  store::DisplayPosition dragTo_;

  // View transform: the floor point at the widget's centre and the zoom.
  double centreX_ = 0.0, centreZ_ = 0.0;
  double scale_ = 60.0;  ///< pixels per metre
  bool fitted_ = false;
  bool autoFit_ = true;  ///< refit on resize: the operator has not zoomed or panned since
};

}  // namespace visnav::ui
