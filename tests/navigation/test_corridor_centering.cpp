// Corridor centering (issue 7, sec. 3.3.1, eq. 3.1) rendered in the default world's corridor
// (walls textured, doors closed; bench/reactive_scenes.h): from a quarter of the width (0.6 m)
// off the centre line the robot returns to the centre. Negative controls: eq. 3.1 with its sign
// flipped drives to the wall; without centering (constant velocity) the offset stays.

#include <QtTest>
#include <cmath>
#include <opencv2/core.hpp>

#include "reactive_test_paths.h"

using namespace visnav;

namespace {

/// Mean |x| (true lateral offset from the centre line) over the last `seconds` of the run.
double meanAbsOffset(const bench::ReactiveRun& r, double seconds) {
  double sum = 0;
  int n = 0;
  for (const auto& s : r.trace)
    if (s.time >= r.seconds - seconds) sum += std::abs(s.x), ++n;
  return n ? sum / n : 1e9;
}

}  // namespace

class TestCorridorCentering : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;

 private slots:
  void initTestCase() { cv::setNumThreads(2); }

  void returnsToTheCentre() {
    const auto r = bench::runReactive(bench::centeringScenario(test::reactivePaths(tmp_), 0.6,
                                                               bench::CenteringVariant::Centering));
    test::logRun("centering", r);
    const double tail = meanAbsOffset(r, 3.0);
    qInfo("centering from 0.60 m: mean |x| over the last 3 s %.3f m, final heading %.1f deg", tail,
          r.theta * 57.2958);
    QVERIFY(!r.collided);
    QVERIFY2(tail <= 0.15, qPrintable(QString::number(tail)));
    QVERIFY2(std::abs(r.theta) <= 10.0 / 57.2958, qPrintable(QString::number(r.theta)));
  }

  void flippedSignDrivesToTheWall() {
    const auto r = bench::runReactive(bench::centeringScenario(
        test::reactivePaths(tmp_), 0.6, bench::CenteringVariant::FlippedSign, 8.0));
    test::logRun("flipped sign", r);
    QVERIFY2(r.collided || r.minClearance < 0.1, qPrintable(QString::number(r.minClearance)));
  }

  void withoutCenteringTheOffsetStays() {
    const auto r = bench::runReactive(bench::centeringScenario(test::reactivePaths(tmp_), 0.6,
                                                               bench::CenteringVariant::Off, 4.0));
    test::logRun("off", r);
    QVERIFY2(meanAbsOffset(r, 2.0) >= 0.5, qPrintable(QString::number(meanAbsOffset(r, 3.0))));
  }
};

QTEST_MAIN(TestCorridorCentering)
#include "test_corridor_centering.moc"
