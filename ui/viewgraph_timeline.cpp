#include "viewgraph_timeline.h"

#include "iteration_chart.h"

#include <QChart>
#include <QLegend>
#include <QLineSeries>
#include <QPen>
#include <QScatterSeries>
#include <QValueAxis>
#include <cmath>

namespace visnav::ui {

ViewGraphTimeline::ViewGraphTimeline(QWidget* parent) : QChartView(parent) {
  IterationAxes axes;
  auto* c = iterationChart(tr("Switching timeline"), tr("cost to goal"), axes);
  QFont titleFont = c->titleFont();
  titleFont.setBold(true);
  c->setTitleFont(titleFont);
  x_ = axes.x;
  y_ = axes.y;
  y_->setLabelFormat("%d");
  y_->setTickType(QValueAxis::TicksDynamic);
  y_->setTickAnchor(0.0);
  y_->setTickInterval(1.0);
  cost_ = new QLineSeries;
  cost_->setName(tr("reference's cost to goal (predicted iterations)"));
  cost_->setPen(QPen(QColor(31, 119, 180), 2.0));
  switches_ = new QScatterSeries;
  switches_->setName(tr("switch"));
  switches_->setMarkerSize(9.0);
  switches_->setColor(QColor(214, 39, 40));
  switches_->setBorderColor(QColor(214, 39, 40).darker(140));
  for (QXYSeries* s : {static_cast<QXYSeries*>(cost_), static_cast<QXYSeries*>(switches_)}) {
    c->addSeries(s);
    s->attachAxis(x_);
    s->attachAxis(y_);
  }
  setChart(c);
  setRenderHint(QPainter::Antialiasing);
  setMinimumHeight(260);
  clear();
}

void ViewGraphTimeline::clear() {
  cost_->clear();
  switches_->clear();
  yMax_ = 1.0;
  last_ = -1.0;
  xMax_ = 50;
  x_->setRange(0, xMax_);
  y_->setTickInterval(0.5);
  y_->setRange(-0.04, yMax_);
}

void ViewGraphTimeline::append(int iteration, double costToGoal, bool switched) {
  if (!(costToGoal >= 0.0) || !std::isfinite(costToGoal)) return;
  if (last_ >= 0.0 && costToGoal != last_) cost_->append(iteration, last_);  // the step
  cost_->append(iteration, costToGoal);
  if (switched) switches_->append(iteration, costToGoal);
  last_ = costToGoal;
  if (costToGoal > yMax_) {
    yMax_ = costToGoal;
    // ticks at round numbers from 0; a little room below for markers at the goal (0)
    const double raw = yMax_ / 4, mag = std::pow(10.0, std::floor(std::log10(raw)));
    const double step = raw <= mag       ? mag
                        : raw <= 2 * mag ? 2 * mag
                        : raw <= 5 * mag ? 5 * mag
                                         : 10 * mag;
    y_->setTickInterval(step);
    y_->setRange(-0.04 * yMax_, std::ceil(1.02 * yMax_ / step) * step);
  }
  if (iteration > xMax_) {
    xMax_ = std::max(iteration, xMax_ * 3 / 2);
    x_->setRange(0, xMax_);
    x_->applyNiceNumbers();
  }
}

int ViewGraphTimeline::pointCount() const {
  return int(cost_->count());
}

int ViewGraphTimeline::markerCount() const {
  return int(switches_->count());
}

int ViewGraphTimeline::markerIteration(int i) const {
  return i >= 0 && i < markerCount() ? int(switches_->at(i).x()) : -1;
}

}  // namespace visnav::ui
