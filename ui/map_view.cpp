#include "map_view.h"

#include <QApplication>
#include <QContextMenuEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "map_document.h"
#include "map_painting.h"

namespace visnav::ui {

using namespace mappaint;

namespace {
constexpr double kMinScale = 2.0, kMaxScale = 2000.0;  // pixels per metre

double distanceToSegment(const QPointF& p, const QPointF& a, const QPointF& b) {
  const QPointF d = b - a;
  const double l2 = d.x() * d.x() + d.y() * d.y();
  const double t = l2 > 0 ? std::clamp(QPointF::dotProduct(p - a, d) / l2, 0.0, 1.0) : 0.0;
  const QPointF q = a + d * t;
  return std::hypot(p.x() - q.x(), p.y() - q.y());
}
}  // namespace

MapView::MapView(QWidget* parent) : QWidget(parent) {
  setObjectName("mapView");
  setMouseTracking(true);
  setFocusPolicy(Qt::ClickFocus);
  setAutoFillBackground(true);
  setBackgroundRole(QPalette::Base);
}

void MapView::setGraph(const store::MapGraph& graph) {
  const bool sameMap = graph.map.id == graph_.map.id;
  graph_ = graph;
  if (!sameMap) fitted_ = false;
  if (selectedNode_ && !findNode(selectedNode_)) selectedNode_ = 0;
  if (selectedEdge_ && std::none_of(graph_.edges.begin(), graph_.edges.end(),
                                    [&](const auto& e) { return e.id == selectedEdge_; }))
    selectedEdge_ = 0;
  if (edgeFrom_ && !findNode(edgeFrom_)) edgeFrom_ = 0;
  if (!fitted_ && !graph_.nodes.empty()) fitToMap();
  update();
}

void MapView::setRobotPose(const std::optional<geometry::RobotPose>& pose) {
  robot_ = pose;
  update();
}

void MapView::setCurrentNode(std::int64_t nodeId) {
  currentNode_ = nodeId;
  update();
}

void MapView::setActivations(const std::map<std::int64_t, double>& activations) {
  activations_ = activations;
  update();
}

void MapView::setRecognitionThreshold(double threshold) {
  threshold_ = threshold;
  update();
}

void MapView::setPlannedPath(const std::vector<std::int64_t>& nodeIds) {
  path_ = nodeIds;
  update();
}

void MapView::setEditable(bool editable) {
  editable_ = editable;
  if (!editable) cancelEdge();
}

void MapView::selectNode(std::int64_t nodeId) {
  if (!findNode(nodeId)) return clearSelection();
  selectedNode_ = nodeId;
  selectedEdge_ = 0;
  update();
  emit nodeSelected(nodeId);
}

void MapView::selectEdge(std::int64_t edgeId) {
  selectedEdge_ = edgeId;
  selectedNode_ = 0;
  update();
  emit edgeSelected(edgeId);
}

void MapView::clearSelection() {
  selectedNode_ = selectedEdge_ = 0;
  update();
  emit selectionCleared();
}

void MapView::beginEdgeFrom(std::int64_t nodeId) {
  if (!editable_ || !findNode(nodeId)) return;
  edgeFrom_ = nodeId;
  setCursor(Qt::CrossCursor);
  update();
}

void MapView::cancelEdge() {
  edgeFrom_ = 0;
  unsetCursor();
  update();
}

store::DisplayPosition MapView::drawnPosition(const store::NodeRecord& node) {
  return node.display.value_or(store::DisplayPosition{node.pose.x, node.pose.z});
}

const store::NodeRecord* MapView::findNode(std::int64_t nodeId) const {
  const auto it = std::find_if(graph_.nodes.begin(), graph_.nodes.end(),
                               [&](const auto& n) { return n.id == nodeId; });
  return it == graph_.nodes.end() ? nullptr : &*it;
}

store::DisplayPosition MapView::floorOf(const store::NodeRecord& node) const {
  return dragging_ && node.id == pressedNode_ ? dragTo_ : drawnPosition(node);
}

QPointF MapView::toWidget(double x, double z) const {
  // Seen from above: x to the left, z up (docs/frames.md).
  return {width() / 2.0 - (x - centreX_) * scale_, height() / 2.0 - (z - centreZ_) * scale_};
}

store::DisplayPosition MapView::toFloor(const QPointF& w) const {
  return {centreX_ - (w.x() - width() / 2.0) / scale_,
          centreZ_ - (w.y() - height() / 2.0) / scale_};
}

QPointF MapView::nodeCentre(std::int64_t nodeId) const {
  const auto* n = findNode(nodeId);
  if (!n) return {};
  const auto f = floorOf(*n);
  return toWidget(f.x, f.z);
}

std::int64_t MapView::nodeAt(const QPointF& w) const {
  std::int64_t best = 0;
  double bestD = kNodeRadius + 4;
  for (const auto& n : graph_.nodes) {
    const QPointF c = nodeCentre(n.id);
    const double d = std::hypot(c.x() - w.x(), c.y() - w.y());
    if (d <= bestD) best = n.id, bestD = d;
  }
  return best;
}

std::pair<QPointF, QPointF> MapView::edgeSegment(const store::EdgeRecord& e) const {
  QPointF a = nodeCentre(e.fromNode), b = nodeCentre(e.toNode);
  const QPointF d = b - a;
  const double len = std::hypot(d.x(), d.y());
  if (len < 1e-6) return {a, b};
  const QPointF u = d / len;
  // Both directions present: each drawn offset to its right, so both arrows show.
  const bool twoWay = std::any_of(graph_.edges.begin(), graph_.edges.end(), [&](const auto& o) {
    return o.fromNode == e.toNode && o.toNode == e.fromNode;
  });
  const QPointF side = twoWay ? QPointF(-u.y(), u.x()) * 4.0 : QPointF();
  const double trim = std::min(kNodeRadius + 4, len / 3);
  return {a + u * trim + side, b - u * trim + side};
}

std::int64_t MapView::edgeAt(const QPointF& w) const {
  std::int64_t best = 0;
  double bestD = 5.0;
  for (const auto& e : graph_.edges) {
    const auto [a, b] = edgeSegment(e);
    const double d = distanceToSegment(w, a, b);
    if (d <= bestD) best = e.id, bestD = d;
  }
  return best;
}

void MapView::fitToMap() {
  double minX = 1e300, maxX = -1e300, minZ = 1e300, maxZ = -1e300;
  const auto take = [&](double x, double z) {
    minX = std::min(minX, x), maxX = std::max(maxX, x);
    minZ = std::min(minZ, z), maxZ = std::max(maxZ, z);
  };
  for (const auto& n : graph_.nodes) {
    const auto f = drawnPosition(n);
    take(f.x, f.z);
  }
  if (robot_) take(robot_->x, robot_->z);
  if (minX > maxX) {
    centreX_ = centreZ_ = 0;
    scale_ = 60;
  } else {
    centreX_ = (minX + maxX) / 2;
    centreZ_ = (minZ + maxZ) / 2;
    const double margin = 70.0;  // pixels around the outermost nodes (labels, bars)
    const double w = std::max(width() - 2 * margin, 50.0),
                 h = std::max(height() - 2 * margin, 50.0);
    const double sx = (maxX - minX) > 1e-6 ? w / (maxX - minX) : kMaxScale;
    const double sz = (maxZ - minZ) > 1e-6 ? h / (maxZ - minZ) : kMaxScale;
    scale_ = std::clamp(std::min({sx, sz, 300.0}), kMinScale, kMaxScale);
  }
  fitted_ = true;
  autoFit_ = true;
  update();
}

void MapView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  if (autoFit_ && fitted_) fitToMap();
}

void MapView::zoomAbout(const QPointF& w, double factor) {
  const auto before = toFloor(w);
  autoFit_ = false;
  scale_ = std::clamp(scale_ * factor, kMinScale, kMaxScale);
  const auto after = toFloor(w);
  centreX_ += before.x - after.x;
  centreZ_ += before.z - after.z;
  update();
}

void MapView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const QRectF area = rect();
  const QPalette& pal = palette();
  drawGrid(
      p, area, scale_, [this](double x, double z) { return toWidget(x, z); },
      [this](QPointF w) {
        const auto f = toFloor(w);
        return std::pair{f.x, f.z};
      },
      pal);

  if (graph_.nodes.empty()) {
    p.setPen(pal.color(QPalette::PlaceholderText));
    p.drawText(area, Qt::AlignCenter,
               graph_.map.id ? tr("The map \"%1\" has no nodes yet: teach waypoints to add some.")
                                   .arg(QString::fromStdString(graph_.map.name))
                             : tr("No map open."));
  }

  // Planned path under everything else.
  if (path_.size() >= 2) {
    QColor c = pal.color(QPalette::Highlight);
    c.setAlpha(90);
    p.setPen(QPen(c, 12, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    QPolygonF line;
    for (const auto id : path_)
      if (findNode(id)) line << nodeCentre(id);
    p.drawPolyline(line);
  }

  for (const auto& e : graph_.edges) {
    const auto [a, b] = edgeSegment(e);
    if (e.id == selectedEdge_) {
      QColor c = pal.color(QPalette::Highlight);
      p.setPen(QPen(c, 7, Qt::SolidLine, Qt::RoundCap));
      p.drawLine(a, b);
    }
    drawEdge(p, a, b, e.type, e.id == selectedEdge_ ? 2.5 : 1.8);
  }
  if (edgeFrom_) {
    p.setPen(QPen(pal.color(QPalette::Highlight), 2, Qt::DashLine));
    p.drawLine(nodeCentre(edgeFrom_), mouse_);
  }

  QFont labelFont = font();
  labelFont.setPointSizeF(labelFont.pointSizeF() * 0.9);
  for (const auto& n : graph_.nodes) {
    const QPointF c = nodeCentre(n.id);
    const auto act = activations_.find(n.id);
    const bool candidate = act != activations_.end();
    const bool recognised = candidate && act->second >= threshold_;
    if (candidate) {  // halo growing with the activation
      QColor halo = recognised ? QColor(0x2e, 0x9d, 0x32) : QColor(0xd8, 0x9c, 0x00);
      halo.setAlpha(int(std::clamp(act->second / threshold_, 0.0, 1.0) * 110));
      p.setPen(Qt::NoPen);
      p.setBrush(halo);
      p.drawEllipse(c, kNodeRadius + 9, kNodeRadius + 9);
    }
    if (n.id == currentNode_) {
      p.setPen(QPen(QColor(0x1e, 0x88, 0xe5), 3.5));
      p.setBrush(Qt::NoBrush);
      p.drawEllipse(c, kNodeRadius + 6, kNodeRadius + 6);
    }
    if (n.id == selectedNode_) {
      p.setPen(QPen(pal.color(QPalette::Highlight), 2, Qt::DashLine));
      p.setBrush(Qt::NoBrush);
      p.drawEllipse(c, kNodeRadius + 10, kNodeRadius + 10);
    }
    const QColor colour = nodeColour(n.type);
    // Candidates below the threshold are hollow, recognised ones filled (fig. 3.3 b-d); the
    // others keep their type's colour.
    const bool hollow = candidate && !recognised;
    drawNodeSymbol(p, c, n.type, kNodeRadius,
                   QPen(n.damaged ? QColor(0xc6, 0x28, 0x28) : colour.darker(160), 1.5),
                   hollow ? QBrush(pal.color(QPalette::Base)) : QBrush(colour));
    if (n.damaged) {
      p.setPen(QPen(QColor(0xc6, 0x28, 0x28), 2.5));
      const double r = kNodeRadius + 2;
      p.drawLine(c + QPointF(-r, -r), c + QPointF(r, r));
      p.drawLine(c + QPointF(-r, r), c + QPointF(r, -r));
    }
    if (candidate) drawActivation(p, c, act->second, threshold_, pal);
    p.setFont(labelFont);
    drawLabel(p, c + QPointF(0, kNodeRadius + 5),
              n.damaged ? tr("%1 (damaged)").arg(nodeLabel(n)) : nodeLabel(n), pal);
    p.setFont(font());
  }
  if (!path_.empty() && findNode(path_.back())) {  // the goal
    const QPointF g = nodeCentre(path_.back());
    p.setPen(QPen(pal.color(QPalette::Text), 2));
    p.drawLine(g + QPointF(0, -kNodeRadius), g + QPointF(0, -kNodeRadius - 22));
    p.setBrush(QColor(0xc6, 0x28, 0x28));
    const QPointF flag[3] = {g + QPointF(0, -kNodeRadius - 22), g + QPointF(13, -kNodeRadius - 17),
                             g + QPointF(0, -kNodeRadius - 12)};
    p.drawPolygon(flag, 3);
  }
  if (robot_) drawRobot(p, toWidget(robot_->x, robot_->z), robot_->theta, pal);

  drawScaleAndAxes(p, area, scale_, pal);
  if (!graph_.nodes.empty()) drawLegend(p, area, pal);
}

void MapView::mousePressEvent(QMouseEvent* event) {
  setFocus(Qt::MouseFocusReason);
  if (event->button() != Qt::LeftButton) return QWidget::mousePressEvent(event);
  const QPointF at = event->position();
  pressAt_ = at;
  if (edgeFrom_) {
    const auto to = nodeAt(at);
    const auto from = edgeFrom_;
    cancelEdge();
    if (to && to != from) emit edgeRequested(from, to);
    return;
  }
  pressedNode_ = nodeAt(at);
  dragging_ = false;
  panning_ = pressedNode_ == 0;
  if (pressedNode_) {
    dragTo_ = drawnPosition(*findNode(pressedNode_));
    selectNode(pressedNode_);
  } else if (const auto e = edgeAt(at)) {
    panning_ = false;
    selectEdge(e);
  } else if (selectedNode_ || selectedEdge_) {
    clearSelection();
  }
}

void MapView::mouseMoveEvent(QMouseEvent* event) {
  const QPointF at = event->position();
  const QPointF delta = at - mouse_;
  mouse_ = at;
  if (edgeFrom_) return update();
  if (!(event->buttons() & Qt::LeftButton)) {
    const auto n = nodeAt(at);
    setCursor(n && editable_ ? Qt::OpenHandCursor : Qt::ArrowCursor);
    return;
  }
  if (pressedNode_ && editable_) {
    if (!dragging_ && (at - pressAt_).manhattanLength() < QApplication::startDragDistance()) return;
    const auto* n = findNode(pressedNode_);
    if (!n) return;
    dragging_ = true;
    setCursor(Qt::ClosedHandCursor);
    const auto start = drawnPosition(*n);
    dragTo_ = {start.x - (at.x() - pressAt_.x()) / scale_,
               start.z - (at.y() - pressAt_.y()) / scale_};
    update();
  } else if (panning_) {
    autoFit_ = false;
    centreX_ += delta.x() / scale_;
    centreZ_ += delta.y() / scale_;
    update();
  }
}

void MapView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return QWidget::mouseReleaseEvent(event);
  const auto node = pressedNode_;
  const bool moved = dragging_;
  const auto to = dragTo_;
  pressedNode_ = 0;
  dragging_ = panning_ = false;
  unsetCursor();
  if (moved) emit nodeMoveRequested(node, to);  // the editor stores it and reloads
  update();
}

void MapView::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) {
    if (const auto n = nodeAt(event->position())) {
      if (editable_) emit renameRequested(n);
      return;
    }
  }
  QWidget::mouseDoubleClickEvent(event);
}

void MapView::wheelEvent(QWheelEvent* event) {
  const double notches = event->angleDelta().y() / 120.0;
  if (notches != 0) zoomAbout(event->position(), std::pow(1.2, notches));
  event->accept();
}

void MapView::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Escape && edgeFrom_) return cancelEdge();
  QWidget::keyPressEvent(event);
}

void MapView::contextMenuEvent(QContextMenuEvent* event) {
  const QPointF at = event->pos();
  const auto n = nodeAt(at);
  const auto e = n ? 0 : edgeAt(at);
  if (n) selectNode(n);
  if (e) selectEdge(e);
  emit contextMenuRequested(n, e, event->globalPos());
}

}  // namespace visnav::ui
