#pragma once
// The reference-view graph of the global-servoing panel: every reference view on a map of the
// scene's view directions (view_map_projection.h), its edges as thin lines, sparse views in
// another colour, the goal, the current reference, the references taken so far, the planned
// path from the reference to the goal, the candidates of the last switching evaluation
// labelled with their total cost, and the camera with its trail. Hovering a view shows its
// name, cost to the goal and hops.

#include <QWidget>
#include <vector>

#include "view_map_projection.h"
#include "viewgraph_session.h"

namespace visnav::ui {

class ViewGraphView : public QWidget {
  Q_OBJECT
 public:
  explicit ViewGraphView(QWidget* parent = nullptr);

  /// A new scene: its views, no model, no run.
  void setScene(const ViewGraphScenePtr& scene);
  /// The trained graph and plan of the scene shown (null: views only).
  void setModel(const ViewGraphModelPtr& model);
  /// A new run: no reference, no candidates, no trail.
  void clearRun();
  void setReference(int view);
  void setCandidates(std::vector<viewgraph::SwitchCandidate> candidates);
  /// The camera now; where it was before stays drawn as its trail.
  void addCameraPose(const Eigen::Isometry3d& pose);

  int reference() const { return reference_; }
  /// The references taken in this run, in order.
  const std::vector<int>& route() const { return route_; }
  /// The planned path drawn (from the reference to the goal), empty before a run.
  std::vector<int> plannedPath() const;
  /// Widget position of view `i`.
  QPointF viewPosition(int i) const;
  /// The view within a few pixels of `p`, -1 if none.
  int viewAt(const QPointF& p) const;
  QString viewToolTip(int view) const;

  QSize sizeHint() const override { return {720, 420}; }
  QSize minimumSizeHint() const override { return {360, 220}; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  bool event(QEvent* event) override;

 private:
  QRectF plotRect() const;
  QPointF toWidget(const QPointF& map) const;
  /// A line between two map points, across the seam when x wraps.
  void drawMapLine(QPainter& p, QPointF a, QPointF b) const;
  void drawGrid(QPainter& p) const;
  void drawLegend(QPainter& p) const;

  ViewGraphScenePtr scene_;
  ViewGraphModelPtr model_;
  ViewMapProjection projection_;
  std::vector<QPointF> views_;  ///< map coordinates
  QPointF start_;
  int reference_ = -1;
  std::vector<int> route_;  ///< the references taken so far, in order
  std::vector<viewgraph::SwitchCandidate> candidates_;
  std::vector<QPointF> trail_;
};

}  // namespace visnav::ui
