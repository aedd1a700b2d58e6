// Turn-around (issue 7, sec. 3.3.2-3.3.3): a textureless wall across the textured corridor of
// the default world, 3.0-3.6 m ahead (bench/reactive_scenes.h), the corridor stack drives. The
// turn-around layer takes the motors because the view ahead is textureless, turns 180 deg and
// the robot drives back without touching the wall. Negative control: with the layer disabled
// obstacle avoidance sees nothing on the plain wall and the robot drives into it.

#include <QtTest>
#include <cmath>
#include <opencv2/core.hpp>

#include "reactive_test_paths.h"

using namespace visnav;

class TestTurnAround : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;

 private slots:
  void initTestCase() { cv::setNumThreads(2); }

  void texturelessWallTriggersTurnAround() {
    const auto r = bench::runReactive(bench::texturelessWallScenario(test::reactivePaths(tmp_), 1));
    test::logRun("textureless wall", r);
    const double first = r.firstWin("turn around");
    QVERIFY2(first >= 0, "turn around never held the motors");
    bool textureless = false;
    for (const auto& s : r.trace)
      textureless = textureless ||
                    (s.layer == "turn around" && s.reason.find("textureless") != std::string::npos);
    QVERIFY(textureless);
    QVERIFY(!r.collided);
    QVERIFY2(std::abs(r.theta) >= 2.6, qPrintable(QString::number(r.theta)));  // turned back
    QVERIFY2(r.z < 6.0, qPrintable(QString::number(r.z)));  // and drove back past the start
  }

  void withoutTurnAroundItHitsTheWall() {
    const auto r =
        bench::runReactive(bench::texturelessWallScenario(test::reactivePaths(tmp_), 1, false));
    test::logRun("turn around disabled", r);
    QVERIFY(r.firstWin("turn around") < 0);
    QVERIFY(r.collided);
  }
};

QTEST_MAIN(TestTurnAround)
#include "test_turn_around.moc"
