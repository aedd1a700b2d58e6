// Negative controls of test_reactive_pillar (same scenes and seeds): without the obstacle
// avoidance layer the robot drives into the pillar; with obstacle avoidance choosing among the
// columns on the obstacle's side it does too. So it is the heading choice away from the obstacle
// (eq. 3.6 fixed) that avoids the pillar, not the scene.

#include <QtTest>
#include <opencv2/core.hpp>

#include "reactive_test_paths.h"

using namespace visnav;

class TestReactivePillarControls : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;

 private slots:
  void initTestCase() { cv::setNumThreads(2); }

  void withoutAvoidanceItCollides() {
    const auto r = bench::runReactive(bench::pillarScenario(test::reactivePaths(tmp_), true, 1,
                                                            bench::PillarLayers::NoAvoidance));
    test::logRun("no avoidance", r);
    QVERIFY(r.collided);
    QVERIFY(r.odometryCollision);
  }

  void turningTowardTheObstacleCollides() {
    const auto r = bench::runReactive(bench::pillarScenario(test::reactivePaths(tmp_), false, 101,
                                                            bench::PillarLayers::TowardObstacle));
    test::logRun("toward the obstacle", r);
    QVERIFY(r.collided);
  }
};

QTEST_MAIN(TestReactivePillarControls)
#include "test_reactive_pillar_controls.moc"
