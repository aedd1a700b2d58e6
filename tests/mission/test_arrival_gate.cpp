// When localization may end a mission leg (core/mission/arrival_gate.h), through the executor
// on scripted inputs: the straight-line gate and its sway control, a layer holding its edge, a
// robot waiting at the end of its course, and the gate by the course frame. Each with a
// negative control.

#include <QtTest>
#include <cmath>

#include "executor_rig.h"
#include "mission_doubles.h"

using namespace visnav;
using namespace visnav::mission;
using mission::testing::lineMap;
using mission::testing::Rig;
using navigation::BehaviourProgress;
using navigation::LocalizationState;

namespace {

MissionSettings noLocalizationArrival() {
  MissionSettings s;
  s.arriveOnLocalization = false;
  return s;
}

}  // namespace

class TestArrivalGate : public QObject {
  Q_OBJECT

 private slots:
  void localizationConfirmsArrival() {
    Rig r(lineMap(3));
    r.ex.launch({3});
    r.at(LocalizationState::AtNode, 1);
    r.step();
    QCOMPARE(r.ex.status().leg, 0);
    r.at(LocalizationState::OnEdge, 1, 2);  // still on the first edge: not done
    for (int i = 0; i < 5; ++i) r.step();
    QCOMPARE(r.ex.status().leg, 0);
    r.at(LocalizationState::OnEdge, 2, 3);  // already on the next leg's edge ...
    r.step();
    // ... but 0.2 m into the 2 m edge: not taken before 0.6 of it (views along a corridor
    // look alike), said once in the log.
    QCOMPARE(r.ex.status().leg, 0);
    QVERIFY(r.logged("not taken before 1.2 m"));
    const double start = r.odom.z;
    for (int i = 0; i < 60 && r.ex.status().leg == 0; ++i) r.step();
    QCOMPARE(r.ex.status().leg, 1);
    QVERIFY2(r.odom.z >= 1.2 && r.odom.z < 1.3, qPrintable(QString::number(r.odom.z - start)));
    QCOMPARE(r.ex.status().legsDone, 1);
    r.at(LocalizationState::AtNode, 3);
    QVERIFY(r.until(MissionState::FinalHoming, 60));
    QCOMPARE(r.ex.status().leg, -1);
    QCOMPARE(r.ex.status().legsDone, 2);  // in final homing every edge is behind
    QVERIFY(r.odom.z >= 2 * 1.2);
    // Negative control: the same localization with arriveOnLocalization off keeps the leg.
    Rig n(lineMap(3), noLocalizationArrival());
    n.ex.launch({3});
    n.at(LocalizationState::AtNode, 1);
    n.step();
    n.at(LocalizationState::AtNode, 2);
    for (int i = 0; i < 5; ++i) n.step();
    QCOMPARE(n.ex.status().leg, 0);
  }

  void swayIsNotProgressAlongTheEdge() {
    // A robot swaying across the corridor drives 0.3 m/s on its odometer but moves on only
    // 0.05 m/s: after 6 s its odometer says 1.8 m of the 2 m edge, its position 0.3 m. An early
    // recognition of the next node is not taken (the gate is 1.2 m in a straight line).
    Rig r(lineMap(3));
    r.ex.launch({3});
    r.at(LocalizationState::AtNode, 1);
    r.step();
    r.sway = 0.5;
    r.at(LocalizationState::AtNode, 2);
    for (int i = 0; i < 60; ++i) r.step();
    qInfo("odometer %.2f m, displacement %.2f m", r.ex.status().numbers.distanceMetres,
          std::hypot(r.odom.x, r.odom.z));
    QVERIFY(r.ex.status().numbers.distanceMetres > 1.2);  // the old, odometer gate would pass
    QCOMPARE(r.ex.status().leg, 0);
    QVERIFY(r.logged("not taken before 1.2 m"));
    // Moving on straight, the same recognition is taken at 1.2 m.
    r.sway = 0.0;
    for (int i = 0; i < 60 && r.ex.status().leg == 0; ++i) r.step();
    QCOMPARE(r.ex.status().leg, 1);
    QVERIFY2(std::hypot(r.odom.x, r.odom.z) >= 1.2 && std::hypot(r.odom.x, r.odom.z) < 1.3,
             qPrintable(QString::number(std::hypot(r.odom.x, r.odom.z))));
  }

  void aLayerHoldingTheEdgeEndsItItself() {
    // Door passing inside the doorway holds its edge: localization recognising the door node
    // there does not end the edge half-way through; the layer's Done does.
    Rig r(lineMap(3));
    r.ex.launch({3});
    r.at(LocalizationState::AtNode, 1);
    r.step();
    r.step();
    r.factory->last->holdsEdge = true;
    r.at(LocalizationState::AtNode, 2);
    for (int i = 0; i < 80; ++i) r.step();  // 2.4 m: far past the 1.2 m gate
    QCOMPARE(r.ex.status().leg, 0);
    r.progress(BehaviourProgress::Done);
    r.step();
    r.step();
    QCOMPARE(r.ex.status().leg, 1);
    QVERIFY(r.logged("done (edge 11: scripted)"));
    // Negative control: the same recognition without the hold ends the edge at the gate.
    Rig n(lineMap(3));
    n.ex.launch({3});
    n.at(LocalizationState::AtNode, 1);
    n.step();
    n.step();
    n.at(LocalizationState::AtNode, 2);
    for (int i = 0; i < 80 && n.ex.status().leg == 0; ++i) n.step();
    QCOMPARE(n.ex.status().leg, 1);
    QVERIFY(n.logged("done (localization: at node 2)"));
  }

  void aRobotWaitingAtTheEndOfItsCourseTakesTheRecognition() {
    // Door passing left the robot 0.6 m into a 1 m edge... here: the course ends after 0.3 m of
    // the 2 m edge and the robot waits there. Recognising the target then ends the edge after
    // 2 s of standing still, though the 1.2 m gate was not reached.
    Rig r(lineMap(3));
    r.ex.launch({3});
    r.at(LocalizationState::AtNode, 1);
    r.step();
    for (int i = 0; i < 10; ++i) r.step();  // 0.3 m
    r.factory->last->twist = {};
    r.at(LocalizationState::AtNode, 2);
    int steps = 0;
    for (; steps < 100 && r.ex.status().leg == 0; ++steps) r.step();
    qInfo("taken after %.1f s still, %.2f m into the edge", 0.1 * steps, r.odom.z);
    QCOMPARE(r.ex.status().leg, 1);
    QVERIFY(steps >= 20 && steps <= 22);
    QVERIFY(r.odom.z < 0.5);
    QVERIFY(r.logged("(localization: at node 2, the robot waiting)"));
    // Negative control: with the wait switched off the edge stays (until its timeout).
    MissionSettings s;
    s.arriveStillSeconds = 0.0;
    Rig n(lineMap(3), s);
    n.ex.launch({3});
    n.at(LocalizationState::AtNode, 1);
    n.step();
    for (int i = 0; i < 10; ++i) n.step();
    n.factory->last->twist = {};
    n.at(LocalizationState::AtNode, 2);
    for (int i = 0; i < 100; ++i) n.step();
    QCOMPARE(n.ex.status().leg, 0);
  }

  void theCourseFrameGatesTheRecognition() {
    // Where the factory sees the target's taught pose, a recognition is taken only near it
    // (max(0.5 m, 0.15 x 2 m)) and with the robot on its heading (0.5 rad).
    Rig r(lineMap(3));
    geometry::RobotPose seen{0.0, 2.6, 0.0};
    r.factory->seenFrom = [&](std::int64_t, const geometry::RobotPose&) { return seen; };
    r.ex.launch({3});
    r.at(LocalizationState::AtNode, 1);
    r.step();
    r.factory->last->twist = {0.0, 0.0};  // the robot stands; the rig moves nothing
    r.factory->last->twist.omega = 0.1;   // (turning: not held still)
    r.at(LocalizationState::AtNode, 2);
    for (int i = 0; i < 30; ++i) r.step();
    QCOMPARE(r.ex.status().leg, 0);  // 2.6 m away
    QVERIFY(r.logged("its taught pose 2.6 m and 0 deg away: not taken before 0.5 m and 29 deg"));
    seen = {0.1, 0.4, 1.57};  // near, but it would start the next edge facing the wall
    for (int i = 0; i < 30; ++i) r.step();
    QCOMPARE(r.ex.status().leg, 0);
    seen = {0.05, 0.4, 0.1};
    r.step();
    r.step();
    QCOMPARE(r.ex.status().leg, 1);
    QVERIFY(r.logged("done (localization: at node 2)"));
  }
};

QTEST_GUILESS_MAIN(TestArrivalGate)
#include "test_arrival_gate.moc"
