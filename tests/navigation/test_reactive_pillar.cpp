// Obstacle avoidance on the confidence-rated ttc grid (issue 7, fig. 3.7), rendered in the
// default world (sim-osg, lock-step, seeded; bench/reactive_scenes.h): a pillar ahead-left and
// ahead-right on a collision course, turn around > obstacle avoidance > constant velocity. No
// collision (SimulatorOracle and the odometry's collision flag), and obstacle avoidance is the
// layer that acted. The negative controls (no avoidance layer; avoidance turning toward the
// obstacle) are in test_reactive_pillar_controls. The benchmark runs 10 seeds per side.

#include <QtTest>
#include <opencv2/core.hpp>

#include "reactive_test_paths.h"

using namespace visnav;

class TestReactivePillar : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;

  void pillar(bool left, std::uint64_t seed) {
    const auto r = bench::runReactive(bench::pillarScenario(test::reactivePaths(tmp_), left, seed));
    test::logRun(left ? "pillar left" : "pillar right", r);
    QVERIFY2(!r.safeStop, r.stopReason.c_str());
    QVERIFY(!r.collided);
    QCOMPARE(r.collisions, std::uint64_t(0));
    QVERIFY(!r.odometryCollision);
    QVERIFY2(r.minClearance >= 0.05, qPrintable(QString::number(r.minClearance)));
    QVERIFY2(r.z > bench::pillarPlace(left).z + 0.5, "did not get past the pillar");
    QVERIFY(r.wins.count("obstacle avoidance") && r.wins.at("obstacle avoidance") >= 2);
    QVERIFY2(!r.wins.count("turn around"), "turn-around in a textured corridor");
  }

 private slots:
  void initTestCase() { cv::setNumThreads(2); }
  void pillarAheadLeft() { pillar(true, 1); }
  void pillarAheadRight() { pillar(false, 101); }
};

QTEST_MAIN(TestReactivePillar)
#include "test_reactive_pillar.moc"
