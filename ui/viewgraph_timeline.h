#pragma once
// The switching timeline of a global servo run (Qt Charts): the reference view's offline cost
// to the goal against the iteration as a step plot, a marker at every switch.

#include <QChartView>

class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace visnav::ui {

class ViewGraphTimeline : public QChartView {
  Q_OBJECT
 public:
  explicit ViewGraphTimeline(QWidget* parent = nullptr);

  void clear();
  /// The reference at `iteration` costs `costToGoal` (negative: no reference); `switched`: it
  /// was switched to in this iteration.
  void append(int iteration, double costToGoal, bool switched);
  int pointCount() const;
  int markerCount() const;
  /// Iteration of switch marker `i`.
  int markerIteration(int i) const;

 private:
  QLineSeries* cost_ = nullptr;
  QScatterSeries* switches_ = nullptr;
  QValueAxis *x_ = nullptr, *y_ = nullptr;
  double yMax_ = 1.0, last_ = -1.0;
  int xMax_ = 50;
};

}  // namespace visnav::ui
