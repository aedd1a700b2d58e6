#include "servo_error_chart.h"

#include "iteration_chart.h"

#include <QChart>
#include <QLegend>
#include <QLineSeries>
#include <QPen>
#include <QValueAxis>
#include <cmath>

namespace visnav::ui {

ServoErrorChart::ServoErrorChart(const QString& title, const QString& unit, QWidget* parent)
    : QChartView(parent) {
  IterationAxes axes;
  auto* c = iterationChart(title, unit, axes);
  x_ = axes.x;
  y_ = axes.y;
  setChart(c);
  setRenderHint(QPainter::Antialiasing);
  setMinimumHeight(220);
  clear();
}

QString ServoErrorChart::title() const {
  return chart()->title();
}

void ServoErrorChart::setSeriesNames(const QStringList& names) {
  for (auto* s : series_) {
    chart()->removeSeries(s);
    delete s;
  }
  series_.clear();
  // six distinguishable colours (the chart theme's palette repeats after five)
  static const QColor kColours[] = {QColor(31, 119, 180), QColor(44, 160, 44),
                                    QColor(255, 127, 14), QColor(148, 103, 189),
                                    QColor(214, 39, 40),  QColor(23, 190, 207)};
  for (const auto& n : names) {
    auto* s = new QLineSeries;
    s->setName(n);
    s->setPen(QPen(kColours[series_.size() % 6], 2.0));
    chart()->addSeries(s);
    s->attachAxis(x_);
    s->attachAxis(y_);
    series_.push_back(s);
  }
  clear();
}

void ServoErrorChart::clear() {
  for (auto* s : series_) s->clear();
  yMax_ = 1e-9;
  xMax_ = 10;
  x_->setRange(0, xMax_);
  y_->setRange(-1, 1);
}

void ServoErrorChart::append(int iteration, const std::vector<double>& values) {
  for (std::size_t i = 0; i < series_.size(); ++i) {
    const double v = i < values.size() && std::isfinite(values[i]) ? values[i] : 0.0;
    series_[i]->append(iteration, v);
    yMax_ = std::max(yMax_, std::abs(v));
  }
  if (iteration > xMax_) {
    xMax_ = std::max(iteration, xMax_ * 3 / 2);
    x_->setRange(0, xMax_);
  }
  y_->setRange(-1.05 * yMax_, 1.05 * yMax_);
}

double ServoErrorChart::value(int i, int index) const {
  const int n = pointCount(i);
  if (index < 0) index += n;
  if (index < 0 || index >= n) return 0.0;
  return series_[std::size_t(i)]->at(index).y();
}

int ServoErrorChart::pointCount(int i) const {
  return i >= 0 && i < int(series_.size()) ? int(series_[std::size_t(i)]->count()) : 0;
}

}  // namespace visnav::ui
