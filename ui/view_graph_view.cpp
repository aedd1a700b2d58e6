#include "view_graph_view.h"

#include <QHelpEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>
#include <cmath>
#include <limits>

namespace visnav::ui {

namespace {

const QColor kDense(46, 125, 50), kSparse(2, 119, 189), kPath(255, 143, 0), kReference(170, 0, 255),
    kGoal(198, 40, 40);
constexpr double kViewRadius = 4.0;

/// The legend's names of dense and sparse views.
std::pair<QString, QString> denseSparseNames(const std::string& scene) {
  if (scene == "globe") return {QObject::tr("land"), QObject::tr("ocean (sparse)")};
  if (scene == "cylinder") return {QObject::tr("panorama"), QObject::tr("sky / ground (sparse)")};
  return {QObject::tr("dense"), QObject::tr("few features")};
}

QString number(double v) {
  return std::isfinite(v) ? QString::number(v, 'f', 0) : QStringLiteral("∞");
}

}  // namespace

ViewGraphView::ViewGraphView(QWidget* parent) : QWidget(parent) {
  setObjectName("viewGraphView");
  setMouseTracking(true);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void ViewGraphView::setScene(const ViewGraphScenePtr& scene) {
  scene_ = scene;
  model_.reset();
  views_.clear();
  if (scene_) {
    projection_ = viewMapProjection(scene_->name);
    for (const auto& v : scene_->views)
      views_.push_back(v.pose ? projection_.place(*v.pose) : QPointF());
    start_ = projection_.place(scene_->start);
  }
  clearRun();
}

void ViewGraphView::setModel(const ViewGraphModelPtr& model) {
  model_ = model;
  update();
}

void ViewGraphView::clearRun() {
  reference_ = -1;
  route_.clear();
  candidates_.clear();
  trail_.clear();
  update();
}

void ViewGraphView::setReference(int view) {
  reference_ = view;
  if (view >= 0 && (route_.empty() || route_.back() != view)) route_.push_back(view);
  update();
}

void ViewGraphView::setCandidates(std::vector<viewgraph::SwitchCandidate> candidates) {
  candidates_ = std::move(candidates);
  update();
}

void ViewGraphView::addCameraPose(const Eigen::Isometry3d& pose) {
  if (!scene_) return;
  trail_.push_back(projection_.place(pose));
  update();
}

std::vector<int> ViewGraphView::plannedPath() const {
  if (!model_ || reference_ < 0) return {};
  return model_->plan.pathFrom(reference_);
}

QRectF ViewGraphView::plotRect() const {
  const int h = fontMetrics().height();
  return QRectF(QPointF(h * 4.0, h * 2.6), QPointF(width() - h * 1.0, height() - h * 3.0));
}

QPointF ViewGraphView::toWidget(const QPointF& m) const {
  const QRectF r = plotRect();
  const auto& pr = projection_;
  return {r.left() + (m.x() - pr.xMin) / (pr.xMax - pr.xMin) * r.width(),
          r.bottom() - (m.y() - pr.yMin) / (pr.yMax - pr.yMin) * r.height()};
}

QPointF ViewGraphView::viewPosition(int i) const {
  return i >= 0 && i < int(views_.size()) ? toWidget(views_[std::size_t(i)]) : QPointF();
}

int ViewGraphView::viewAt(const QPointF& p) const {
  int best = -1;
  double bestD = 2.5 * kViewRadius;
  for (int i = 0; i < int(views_.size()); ++i) {
    const double d = QLineF(p, viewPosition(i)).length();
    if (d <= bestD) bestD = d, best = i;
  }
  return best;
}

QString ViewGraphView::viewToolTip(int view) const {
  if (!scene_ || view < 0 || view >= int(views_.size())) return {};
  const auto& v = scene_->views[std::size_t(view)];
  QString t = tr("<b>%1</b> (view %2)").arg(QString::fromStdString(v.name)).arg(view);
  if (view == scene_->goal) t += tr(" — goal");
  t += scene_->sparse[std::size_t(view)] ? tr("<br>sparse region") : tr("<br>dense region");
  if (model_) {
    const auto& plan = model_->plan;
    t += model_->plan.reachable(view) ? tr("<br>cost to goal %1 iterations, %2 hops")
                                            .arg(number(plan.costToGoal[std::size_t(view)]))
                                            .arg(plan.hops[std::size_t(view)])
                                      : tr("<br>goal unreachable");
    t += tr("<br>%1 neighbours").arg(model_->graph.neighbours(view).size());
  } else {
    t += tr("<br>(train the cost model for costs)");
  }
  for (const auto& c : candidates_)
    if (c.view == view)
      t += tr("<br>last evaluation: %1 to the view + %2 = total %3 (%4 matches)")
               .arg(number(c.toView), number(c.toGoal), number(c.total))
               .arg(c.matches);
  return t;
}

bool ViewGraphView::event(QEvent* e) {
  if (e->type() == QEvent::ToolTip) {
    auto* help = static_cast<QHelpEvent*>(e);
    const int v = viewAt(help->pos());
    if (v >= 0)
      QToolTip::showText(help->globalPos(), viewToolTip(v), this);
    else
      QToolTip::hideText();
    return true;
  }
  return QWidget::event(e);
}

void ViewGraphView::drawMapLine(QPainter& p, QPointF a, QPointF b) const {
  if (projection_.atPole(a)) a.setX(b.x());  // straight to or from the pole's line
  if (projection_.atPole(b)) b.setX(a.x());
  const double d = projection_.dx(a.x(), b.x());
  const QPointF end(a.x() + d, b.y());
  p.drawLine(toWidget(a), toWidget(end));
  if (std::abs(end.x() - b.x()) > 1e-9)  // across the seam: the other half from b's side
    p.drawLine(toWidget(QPointF(b.x() - d, a.y())), toWidget(b));
}

void ViewGraphView::drawGrid(QPainter& p) const {
  const QRectF r = plotRect();
  const auto& pr = projection_;
  const QColor text = palette().color(QPalette::Text);
  QColor grid = palette().color(QPalette::Mid);
  grid.setAlpha(90);
  const QFontMetricsF fm(font());
  p.setPen(QPen(grid, 1.0, Qt::DotLine));
  for (double x = std::ceil(pr.xMin / pr.xStep) * pr.xStep; x <= pr.xMax + 1e-9; x += pr.xStep) {
    const double wx = toWidget({x, 0}).x();
    p.setPen(QPen(grid, 1.0, Qt::DotLine));
    p.drawLine(QPointF(wx, r.top()), QPointF(wx, r.bottom()));
    p.setPen(text);
    const QString label = QString::number(x);
    p.drawText(QPointF(wx - fm.horizontalAdvance(label) / 2, r.bottom() + fm.ascent() + 3), label);
  }
  for (double y = std::ceil(pr.yMin / pr.yStep) * pr.yStep; y <= pr.yMax + 1e-9; y += pr.yStep) {
    const double wy = toWidget({0, y}).y();
    p.setPen(QPen(grid, 1.0, Qt::DotLine));
    p.drawLine(QPointF(r.left(), wy), QPointF(r.right(), wy));
    p.setPen(text);
    const QString label = QString::number(y);
    p.drawText(QPointF(r.left() - fm.horizontalAdvance(label) - 4, wy + fm.ascent() / 2 - 1),
               label);
  }
  p.setPen(QPen(palette().color(QPalette::Mid), 1.0));
  p.drawRect(r);
  p.setPen(text);
  p.drawText(QRectF(r.left(), r.bottom() + fm.height() + 2, r.width(), fm.height() + 2),
             Qt::AlignHCenter, pr.xTitle);
  p.save();
  p.translate(fm.height() * 0.3, r.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-r.height() / 2, 0, r.height(), fm.height() + 2), Qt::AlignHCenter, pr.yTitle);
  p.restore();
}

void ViewGraphView::drawLegend(QPainter& p) const {
  const QFontMetricsF fm(font());
  const auto [dense, sparse] = denseSparseNames(scene_->name);
  double x = plotRect().left();
  const double y = fm.height() * 1.2;
  const auto item = [&](const QString& label, auto&& marker) {
    marker(QPointF(x + 6, y));
    p.setPen(palette().color(QPalette::Text));
    p.drawText(QPointF(x + 15, y + fm.ascent() / 2 - 1), label);
    x += 15 + fm.horizontalAdvance(label) + fm.height();
  };
  const auto dot = [&](const QColor& c) {
    return [&p, c](QPointF at) {
      p.setPen(Qt::NoPen);
      p.setBrush(c);
      p.drawEllipse(at, kViewRadius, kViewRadius);
    };
  };
  const auto ring = [&](const QColor& c) {
    return [&p, c](QPointF at) {
      p.setPen(QPen(c, 2.5));
      p.setBrush(Qt::NoBrush);
      p.drawEllipse(at, 6.0, 6.0);
    };
  };
  item(dense, dot(kDense));
  item(sparse, dot(kSparse));
  item(tr("goal"), ring(kGoal));
  item(tr("reference"), ring(kReference));
  item(tr("references taken"), [&](QPointF at) {
    p.setPen(QPen(kReference, 2.0, Qt::DashLine));
    p.drawLine(at - QPointF(6, 0), at + QPointF(6, 0));
  });
  item(tr("planned path"), [&](QPointF at) {
    p.setPen(QPen(kPath, 3.0));
    p.drawLine(at - QPointF(6, 0), at + QPointF(6, 0));
  });
  item(tr("camera and its trail"), [&](QPointF at) {
    p.setPen(QPen(palette().color(QPalette::Text), 2.5));
    p.drawLine(at - QPointF(5, 5), at + QPointF(5, 5));
    p.drawLine(at - QPointF(5, -5), at + QPointF(5, -5));
  });
  item(tr("candidate's predicted total cost"), [&](QPointF at) {
    const QRectF box(at.x() - 7, at.y() - fm.height() / 2, 14, fm.height());
    p.setPen(palette().color(QPalette::Mid));
    p.setBrush(Qt::NoBrush);
    p.drawRoundedRect(box, 3, 3);
    p.setPen(palette().color(QPalette::Text));
    p.drawText(box, Qt::AlignCenter, QStringLiteral("n"));
  });
}

void ViewGraphView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().color(QPalette::Base));
  if (!scene_) {
    p.setPen(palette().color(QPalette::Text));
    p.drawText(rect(), Qt::AlignCenter, tr("Loading the scene…"));
    return;
  }
  drawGrid(p);
  drawLegend(p);
  p.setClipRect(plotRect().adjusted(-8, -8, 8, 8));
  const QColor text = palette().color(QPalette::Text);
  if (model_) {  // edges
    QColor edge = text;
    edge.setAlpha(45);
    p.setPen(QPen(edge, 1.0));
    for (const auto& e : model_->graph.edges())
      drawMapLine(p, views_[std::size_t(e.a)], views_[std::size_t(e.b)]);
  }
  const auto path = plannedPath();
  p.setPen(QPen(kPath, 3.5, Qt::SolidLine, Qt::RoundCap));
  for (std::size_t i = 1; i < path.size(); ++i)
    drawMapLine(p, views_[std::size_t(path[i - 1])], views_[std::size_t(path[i])]);
  p.setPen(QPen(kReference, 2.0, Qt::DashLine, Qt::RoundCap));  // the references taken
  for (std::size_t i = 1; i < route_.size(); ++i)
    drawMapLine(p, views_[std::size_t(route_[i - 1])], views_[std::size_t(route_[i])]);
  if (trail_.size() > 1) {  // the camera's trail
    QColor t = text;
    t.setAlpha(150);
    p.setPen(QPen(t, 1.5));
    for (std::size_t i = 1; i < trail_.size(); ++i) drawMapLine(p, trail_[i - 1], trail_[i]);
  }
  for (std::size_t i = 0; i < views_.size(); ++i)
    if (projection_.atPole(views_[i])) {  // the pole view is the whole line
      QColor c = int(i) == scene_->goal ? kGoal : scene_->sparse[i] ? kSparse : kDense;
      c.setAlpha(110);
      const QRectF r = plotRect();
      const double y = toWidget(views_[i]).y();
      p.setPen(QPen(c, 3.0));
      p.drawLine(QPointF(r.left(), y), QPointF(r.right(), y));
    }
  p.setPen(Qt::NoPen);
  for (std::size_t i = 0; i < views_.size(); ++i) {
    p.setBrush(scene_->sparse[i] ? kSparse : kDense);
    p.drawEllipse(toWidget(views_[i]), kViewRadius, kViewRadius);
  }
  p.setBrush(Qt::NoBrush);
  const QPointF goal = viewPosition(scene_->goal);
  p.setPen(QPen(kGoal, 3.0));
  p.drawEllipse(goal, 9.0, 9.0);
  const QPointF start = toWidget(start_);
  p.setPen(QPen(text, 1.5));
  p.drawRect(QRectF(start - QPointF(5, 5), QSizeF(10, 10)));
  QFont bold = font();
  bold.setBold(true);
  p.setFont(bold);
  const QRectF plot = plotRect();
  // left of `at` (the candidates' labels go right), or right of it at the left edge
  const auto label = [&](QPointF at, const QString& t, double gap) {
    const double w = QFontMetricsF(bold).horizontalAdvance(t);
    p.drawText(at.x() - gap - w < plot.left() ? at + QPointF(gap, -6) : at + QPointF(-gap - w, -6),
               t);
  };
  p.setPen(kGoal);
  label(goal, tr("goal"), 12);
  p.setPen(text);
  label(start, tr("start"), 9);
  if (reference_ >= 0) {
    p.setPen(QPen(kReference, 3.0));
    p.drawEllipse(viewPosition(reference_), 7.0, 7.0);
  }
  // candidates of the last evaluation: their total (the chosen minimum in bold)
  const viewgraph::SwitchCandidate* best = nullptr;
  for (const auto& c : candidates_)
    if (std::isfinite(c.total) && (!best || c.total < best->total)) best = &c;
  QFont small = font();
  small.setPointSizeF(font().pointSizeF() * 0.9);
  for (const auto& c : candidates_) {
    QFont f = small;
    f.setBold(&c == best);
    p.setFont(f);
    const QString label = number(c.total);
    const QFontMetricsF fm(f);
    const QSizeF size(fm.horizontalAdvance(label) + 6, fm.height());
    const QPointF v = viewPosition(c.view);
    // below right of the view; above it on the bottom line, left of it on the right edge
    QPointF at = v + QPointF(7, 4);
    if (at.y() + size.height() > plot.bottom()) at.setY(v.y() - 4 - size.height());
    if (at.x() + size.width() > plot.right()) at.setX(v.x() - 7 - size.width());
    const QRectF box(at, size);
    QColor bg = palette().color(QPalette::Base);
    bg.setAlpha(210);
    p.setPen(QPen(&c == best ? kReference : palette().color(QPalette::Mid), 1.0));
    p.setBrush(bg);
    p.drawRoundedRect(box, 3, 3);
    p.setPen(text);
    p.drawText(box, Qt::AlignCenter, label);
  }
  if (!trail_.empty()) {
    QPointF at = trail_.back();
    for (auto it = trail_.rbegin(); it != trail_.rend() && projection_.atPole(at); ++it)
      at.setX(it->x());  // at a pole: where the trail reached its line
    const QPointF cam = toWidget(at);
    p.setPen(QPen(text, 3.0));
    p.drawLine(cam - QPointF(6, 6), cam + QPointF(6, 6));
    p.drawLine(cam - QPointF(6, -6), cam + QPointF(6, -6));
  }
}

}  // namespace visnav::ui
