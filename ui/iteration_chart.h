#pragma once
// A chart of values against the servo iteration, shared by the servo panel's error plots and the
// global-servoing timeline: the title, the legend on top, narrow margins, an "iteration" x axis
// with integer labels and a y axis titled `yTitle`, both attached to the chart.

#include <QString>

class QChart;
class QValueAxis;

namespace visnav::ui {

struct IterationAxes {
  QValueAxis* x = nullptr;
  QValueAxis* y = nullptr;
};

/// A new chart (owned by the caller until QChartView::setChart) and its two axes.
QChart* iterationChart(const QString& title, const QString& yTitle, IterationAxes& axes);

}  // namespace visnav::ui
