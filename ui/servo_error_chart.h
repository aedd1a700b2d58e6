#pragma once
// A live plot of six error components against the iteration (Qt Charts): one line per
// component, the y range following the data symmetrically about zero.

#include <QChartView>
#include <QStringList>
#include <vector>

class QLineSeries;
class QValueAxis;

namespace visnav::ui {

class ServoErrorChart : public QChartView {
  Q_OBJECT
 public:
  ServoErrorChart(const QString& title, const QString& unit, QWidget* parent = nullptr);

  /// One series per name (replaces the old ones, clears the data).
  void setSeriesNames(const QStringList& names);
  void clear();
  void append(int iteration, const std::vector<double>& values);
  int seriesCount() const { return int(series_.size()); }
  /// Points in series `i` (for tests).
  int pointCount(int i = 0) const;
  /// Value of series `i` at point `index` (negative: from the end, -1 the last); 0 when absent.
  double value(int i, int index) const;
  QString title() const;

 private:
  std::vector<QLineSeries*> series_;
  QValueAxis* x_ = nullptr;
  QValueAxis* y_ = nullptr;
  double yMax_ = 1e-9;
  int xMax_ = 10;
};

}  // namespace visnav::ui
