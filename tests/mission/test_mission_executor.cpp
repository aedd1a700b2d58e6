// The mission executor on scripted inputs: localization results, layer-stack progress from
// test-only behaviour doubles, odometry and time. Every transition of docs/missions.md, each
// with a negative control (when localization may end a leg: test_arrival_gate.cpp).

#include <QtTest>
#include <cmath>

#include "executor_rig.h"
#include "mission_doubles.h"
#include "visnav/mission/mission_executor.h"
#include "visnav/mission/registry_behaviour_factory.h"
#include "visnav/navigation/navigation_error.h"

using namespace visnav;
using namespace visnav::mission;
using mission::testing::lineMap;
using mission::testing::Rig;
using mission::testing::ScriptedFactory;
using navigation::BehaviourProgress;
using navigation::LocalizationState;

namespace {

store::FailurePolicy policy(store::FailurePolicy::Kind k, int n = 0, double s = 0.0) {
  store::FailurePolicy p;
  p.kind = k;
  p.retries = n;
  p.waitSeconds = s;
  return p;
}

MissionSettings noLocalizationArrival() {
  MissionSettings s;
  s.arriveOnLocalization = false;
  return s;
}

}  // namespace

class TestMissionExecutor : public QObject {
  Q_OBJECT

 private slots:
  void fullRunVisitsEveryNominalState() {
    Rig r(lineMap(3), noLocalizationArrival());
    QCOMPARE(r.state(), MissionState::Idle);
    r.step();
    QVERIFY(!r.drive);
    r.ex.launch({3});
    r.at(LocalizationState::Lost);
    r.step();
    QCOMPARE(r.state(), MissionState::Localizing);
    QCOMPARE(r.ex.status().goal, std::int64_t(3));
    r.step();
    QCOMPARE(r.state(), MissionState::Localizing);  // LOST is not a start
    r.at(LocalizationState::AtNode, 1);
    r.step();
    // Localized -> planned -> on edge 1 of 2 with the edge's behaviour set, in one step.
    QCOMPARE(r.state(), MissionState::Traversing);
    QCOMPARE(r.ex.status().leg, 0);
    QCOMPARE(r.ex.status().legs, 2);
    QCOMPARE(r.ex.status().route, (std::vector<std::int64_t>{1, 2, 3}));
    QCOMPARE(r.ex.status().behaviours,
             (std::vector<std::string>{"door_passing", "obstacle_avoidance"}));
    QVERIFY(r.drive);
    QCOMPARE(r.factory->edgeCalls[11], 1);
    QVERIFY(r.logged("planning -> traversing"));
    // Progress grows with odometry; the ETA shrinks.
    r.step();
    const double eta0 = r.ex.status().etaSeconds.value();
    const double p0 = r.ex.status().routeProgress;
    for (int i = 0; i < 20; ++i) r.step();
    QVERIFY(r.ex.status().routeProgress > p0 + 0.1);
    QVERIFY(r.ex.status().etaSeconds.value() < eta0 - 1.0);
    QCOMPARE(r.state(), MissionState::Traversing);  // no Done from the stack yet
    r.progress(BehaviourProgress::Done);
    r.step();
    r.step();
    QCOMPARE(r.ex.status().leg, 1);
    QCOMPARE(r.ex.status().behaviours,
             (std::vector<std::string>{"corridor_following", "obstacle_avoidance", "turn_around"}));
    r.progress(BehaviourProgress::Done);
    r.step();
    r.step();
    QCOMPARE(r.state(), MissionState::FinalHoming);
    QCOMPARE(r.factory->homingCalls, 1);
    QVERIFY(r.drive);
    r.ttc = 1.7;
    r.step();
    r.progress(BehaviourProgress::Done);
    r.step();
    r.step();
    QCOMPARE(r.state(), MissionState::Done);
    QVERIFY(!r.drive);
    QVERIFY(!r.stack);
    QCOMPARE(r.finished.size(), std::size_t(1));
    const auto& run = r.finished[0];
    QCOMPARE(run.state, MissionState::Done);
    QCOMPARE(run.numbers.minTtcSeconds.value(), 1.7);
    QVERIFY(run.numbers.distanceMetres > 0.5);
    QVERIFY(std::abs(run.numbers.durationSeconds - (r.time - 0.2)) < 1e-9);
    QCOMPARE(r.ex.status().routeProgress, 1.0);
    // Done is terminal: more steps change nothing, no second run is recorded.
    for (int i = 0; i < 50; ++i) r.step();
    QCOMPARE(r.state(), MissionState::Done);
    QCOMPARE(r.finished.size(), std::size_t(1));
  }

  void theStartHeadingReachesTheFactory() {
    // The heading measured at the recognised start node orients the course frame.
    Rig r(lineMap(3));
    r.ex.launch({3});
    r.at(LocalizationState::AtNode, 1);
    r.loc = [&] {
      auto l = std::make_shared<navigation::LocalizationStatus>(*r.loc);
      l->headingToNode = -0.2;
      return l;
    }();
    r.step();
    QCOMPARE(int(r.factory->localized.size()), 1);
    QCOMPARE(r.factory->localized[0].first, std::int64_t(1));
    QCOMPARE(r.factory->localized[0].second.value_or(0.0), -0.2);
    QVERIFY(r.logged("turned -11.5 deg from its taught view"));
    // On an edge (no node view compared) no heading is passed on.
    Rig e(lineMap(3));
    e.ex.launch({3});
    e.at(LocalizationState::OnEdge, 1, 2);
    e.step();
    QCOMPARE(int(e.factory->localized.size()), 1);
    QVERIFY(!e.factory->localized[0].second);
  }

  void finalHomingWithoutStackNeedsLocalization() {
    Rig r(lineMap(2));
    r.factory->noHoming = true;
    r.ex.launch({2});
    r.at(LocalizationState::AtNode, 1);
    r.step();
    r.at(LocalizationState::AtNode, 2);
    QVERIFY(r.until(MissionState::FinalHoming, 60));
    r.step();
    QCOMPARE(r.state(), MissionState::Done);
    QVERIFY(r.logged("no final homing"));
    // Negative control: never recognised at the goal -> Failed after the timeout.
    MissionSettings s;
    s.finalHomingTimeout = 3.0;
    Rig n(lineMap(2), s);
    n.factory->noHoming = true;
    n.ex.launch({2});
    n.at(LocalizationState::AtNode, 1);
    n.step();
    n.at(LocalizationState::AtNode, 2);
    QVERIFY(n.until(MissionState::FinalHoming, 60));
    const double homingStart = n.time;
    n.at(LocalizationState::OnEdge, 1, 2);
    QVERIFY(n.until(MissionState::Failed, 100));
    QVERIFY(n.time - homingStart < 4.0);
  }

  void pauseStopsAndResumeContinuesWithoutCountingThePause() {
    MissionSettings s = noLocalizationArrival();
    s.edgeTimeout = 5.0;
    Rig r(lineMap(3), s);
    r.ex.launch({3});
    r.at(LocalizationState::AtNode, 1);
    r.step();
    for (int i = 0; i < 20; ++i) r.step();  // 2 s on the edge
    const auto stack = r.stack;
    r.ex.pause();
    r.step();
    const double dist = r.ex.status().numbers.distanceMetres;
    QCOMPARE(r.state(), MissionState::Paused);
    QCOMPARE(r.ex.status().interrupted, MissionState::Traversing);
    QVERIFY(!r.drive);
    QCOMPARE(r.stack, stack);                // kept: the task only disables it
    for (int i = 0; i < 100; ++i) r.step();  // 10 s paused: longer than the edge timeout
    QCOMPARE(r.state(), MissionState::Paused);
    QCOMPARE(r.ex.status().numbers.distanceMetres, dist);
    r.ex.resume();
    r.step();
    QCOMPARE(r.state(), MissionState::Traversing);
    QCOMPARE(r.ex.status().leg, 0);
    QVERIFY(r.drive);
    QCOMPARE(r.stack, stack);
    QCOMPARE(r.factory->edgeCalls[11], 1);
    // The remaining edge time is about 3 s: not failed after 2.5 s, failed after 3.5 s.
    for (int i = 0; i < 25; ++i) r.step();
    QVERIFY(!r.logged("failed"));
    for (int i = 0; i < 10; ++i) r.step();
    QVERIFY(r.logged("not done within"));
    QVERIFY(r.logged("operator pause"));
    QVERIFY(r.logged("operator resume"));
  }

  void resumeWithoutPauseChangesNothing() {
    Rig r(lineMap(3));
    r.ex.launch({3});
    r.at(LocalizationState::AtNode, 1);
    r.step();
    const auto events = r.ex.status().events.size();
    r.ex.resume();
    r.step();
    QCOMPARE(r.state(), MissionState::Traversing);
    QCOMPARE(r.ex.status().events.size(), events);
  }

  void abortEndsTheRunAndClearsTheQueue() {
    Rig r(lineMap(3));
    r.ex.launch({3, 1});
    r.at(LocalizationState::AtNode, 1);
    r.step();
    QCOMPARE(r.ex.status().queue, (std::vector<std::int64_t>{1}));
    r.ex.abort();
    r.step();
    QCOMPARE(r.state(), MissionState::Aborted);
    QVERIFY(!r.drive);
    QVERIFY(!r.stack);
    QVERIFY(r.ex.status().queue.empty());
    QCOMPARE(r.finished.size(), std::size_t(1));
    QCOMPARE(r.finished[0].state, MissionState::Aborted);
    QCOMPARE(r.finished[0].reason, std::string("operator abort"));
    for (int i = 0; i < 20; ++i) r.step();
    QCOMPARE(r.state(), MissionState::Aborted);  // the queued goal does not start
    // Abort while paused works too.
    Rig p(lineMap(3));
    p.ex.launch({3});
    p.at(LocalizationState::AtNode, 1);
    p.step();
    p.ex.pause();
    p.step();
    p.ex.abort();
    p.step();
    QCOMPARE(p.state(), MissionState::Aborted);
  }

  void emergencyStopHoldsUntilReleasedThenRelocalizes() {
    Rig r(lineMap(3));
    r.ex.launch({3});
    r.at(LocalizationState::AtNode, 1);
    r.step();
    r.estop = true;
    r.step();
    QCOMPARE(r.state(), MissionState::EStopped);
    QVERIFY(!r.drive);
    QVERIFY(!r.stack);
    r.ex.resume();
    r.step();
    QCOMPARE(r.state(), MissionState::EStopped);  // still latched: refused
    QVERIFY(r.logged("resume refused"));
    r.estop = false;
    r.step();
    QCOMPARE(r.state(), MissionState::EStopped);  // released, but waits for the operator
    r.ex.resume();
    r.step();
    QCOMPARE(r.state(), MissionState::Localizing);
    QCOMPARE(r.relocalizeRequests.size(), std::size_t(1));
    QCOMPARE(r.relocalizeRequests[0].node, std::int64_t(0));
    // The old localization result (before the request) does not count; a new one does.
    r.step();
    QCOMPARE(r.state(), MissionState::Localizing);
    r.at(LocalizationState::AtNode, 2);
    r.step();
    QCOMPARE(r.state(), MissionState::Traversing);
    QCOMPARE(r.ex.status().route, (std::vector<std::int64_t>{2, 3}));
  }

  void lostStopsThenBoundedRelocalizationThenAwaitsOperator() {
    MissionSettings s = noLocalizationArrival();
    s.lostGrace = 1.0;
    s.relocalizationAttempts = 3;
    s.relocalizationTimeout = 2.0;
    Rig r(lineMap(3), s);
    r.ex.launch({3});
    r.at(LocalizationState::AtNode, 1);
    r.step();
    r.at(LocalizationState::Lost);
    for (int i = 0; i < 5; ++i) r.step();  // 0.5 s: within the grace period
    QCOMPARE(r.state(), MissionState::Traversing);
    QVERIFY(r.until(MissionState::Lost, 10));
    QVERIFY(!r.drive);
    QVERIFY(!r.stack);
    QCOMPARE(r.relocalizeRequests.size(), std::size_t(1));
    // Localization keeps saying LOST: exactly 3 attempts, then the operator.
    auto publishLost = [&r] {
      r.at(LocalizationState::Lost);
      r.step();
    };
    for (int i = 0; i < 100 && r.state() == MissionState::Lost; ++i) publishLost();
    QCOMPARE(r.state(), MissionState::AwaitingOperator);
    QCOMPARE(r.relocalizeRequests.size(), std::size_t(3));
    QVERIFY(r.time < 1.2 + 3 * 2.0 + 0.5);
    for (int i = 0; i < 500; ++i) publishLost();  // 50 s: no more attempts, never drives
    QCOMPARE(r.state(), MissionState::AwaitingOperator);
    QCOMPARE(r.relocalizeRequests.size(), std::size_t(3));
    QVERIFY(!r.drive);
    // The operator says where the robot is.
    r.ex.relocalize(2);
    r.step();
    QCOMPARE(r.state(), MissionState::Localizing);
    QCOMPARE(r.relocalizeRequests.back().node, std::int64_t(2));
    r.at(LocalizationState::AtNode, 2);
    r.step();
    QCOMPARE(r.state(), MissionState::Traversing);
    QCOMPARE(r.ex.status().edgeFrom, std::int64_t(2));
    QVERIFY_THROWS_EXCEPTION(navigation::NavigationError, r.ex.relocalize(99));
  }

  // The operator's "relocalize here / at node N" outside LOST: the localization is told, the
  // log says so, and a running mission goes on where it was (the control: from LOST the same
  // command restarts at Localizing, above).
  void theOperatorRelocalizesInAnyState() {
    Rig r(lineMap(3), noLocalizationArrival());
    r.ex.relocalize(2);  // no mission yet
    r.step();
    QCOMPARE(r.state(), MissionState::Idle);
    QCOMPARE(r.relocalizeRequests.size(), std::size_t(1));
    QCOMPARE(r.relocalizeRequests.back().node, std::int64_t(2));
    QVERIFY(r.logged("operator: the robot is at"));
    r.ex.launch({3});
    r.at(LocalizationState::AtNode, 1);
    QVERIFY(r.until(MissionState::Traversing, 20));
    const auto edge = r.ex.status().edgeFrom;
    r.ex.relocalize();
    r.step();
    QCOMPARE(r.state(), MissionState::Traversing);
    QCOMPARE(r.ex.status().edgeFrom, edge);
    QVERIFY(r.drive);
    QCOMPARE(r.relocalizeRequests.size(), std::size_t(2));
    QCOMPARE(r.relocalizeRequests.back().node, std::int64_t(0));
    QVERIFY(r.logged("operator: relocalize here"));
  }

  void relocalizationSucceedsOnTheSecondAttempt() {
    MissionSettings s = noLocalizationArrival();
    s.relocalizationTimeout = 2.0;
    Rig r(lineMap(3), s);
    r.ex.launch({3});
    r.at(LocalizationState::AtNode, 1);
    r.step();
    r.at(LocalizationState::Lost);
    QVERIFY(r.until(MissionState::Lost, 20));
    for (int i = 0; i < 25; ++i) {
      r.at(LocalizationState::Lost);
      r.step();
    }
    QCOMPARE(r.ex.status().relocalizationAttempt, 2);
    r.at(LocalizationState::OnEdge, 1, 2);
    r.step();
    QCOMPARE(r.state(), MissionState::Traversing);
    QVERIFY(r.logged("relocalized"));
  }

  void localizingTimesOutIntoLost() {
    MissionSettings s;
    s.localizeTimeout = 2.0;
    Rig r(lineMap(3), s);
    r.ex.launch({3});
    r.at(LocalizationState::Lost);
    r.step();
    for (int i = 0; i < 15; ++i) r.step();
    QCOMPARE(r.state(), MissionState::Localizing);
    QVERIFY(r.until(MissionState::Lost, 10));
    QCOMPARE(r.relocalizeRequests.size(), std::size_t(1));
  }

  void retryPolicyRetriesNTimesThenReplansThenFails() {
    Rig r(lineMap(3, policy(store::FailurePolicy::Kind::Retry, 2)), noLocalizationArrival());
    r.ex.launch({3});
    r.at(LocalizationState::AtNode, 1);
    r.step();
    for (int k = 0; k < 3; ++k) {
      QCOMPARE(r.ex.status().edgeAttempt, k + 1);
      r.progress(BehaviourProgress::Failed);
      r.step();
      r.step();
    }
    // 1 + 2 retries, then replan without the edge: no other route -> Failed with an event.
    QCOMPARE(r.factory->edgeCalls[11], 3);
    QCOMPARE(r.state(), MissionState::Failed);
    QCOMPARE(r.finished.size(), std::size_t(1));
    QCOMPARE(r.finished[0].state, MissionState::Failed);
    QVERIFY(r.logged("failure policy retry 2"));
    QVERIFY(r.logged("no route"));
  }

  void abortPolicyEndsAtOnce() {
    Rig r(lineMap(3, policy(store::FailurePolicy::Kind::Abort)), noLocalizationArrival());
    r.ex.launch({3});
    r.at(LocalizationState::AtNode, 1);
    r.step();
    r.progress(BehaviourProgress::Failed);
    r.step();
    r.step();
    QCOMPARE(r.state(), MissionState::Aborted);
    QCOMPARE(r.factory->edgeCalls[11], 1);
    QVERIFY(QString::fromStdString(r.finished.at(0).reason).contains("failure policy abort"));
  }

  void waitPolicyWaitsOnceThenFails() {
    Rig r(lineMap(3, policy(store::FailurePolicy::Kind::Wait, 0, 3.0)), noLocalizationArrival());
    r.ex.launch({3});
    r.at(LocalizationState::AtNode, 1);
    r.step();
    r.progress(BehaviourProgress::Failed);
    r.step();
    r.step();
    QCOMPARE(r.state(), MissionState::Traversing);
    QVERIFY(!r.drive);  // waiting for the way to clear
    const double t0 = r.time;
    while (r.factory->edgeCalls[11] < 2 && r.time < t0 + 10) r.step();
    QVERIFY(std::abs(r.time - t0 - 3.0) < 0.25);
    QVERIFY(r.drive);
    r.progress(BehaviourProgress::Failed);
    r.step();
    r.step();
    QCOMPARE(r.state(), MissionState::Failed);
    QCOMPARE(r.factory->edgeCalls[11], 2);
  }

  void replanPolicyTakesAnotherRoute() {
    // 1 -> 2 -> 3 and a detour 1 -> 4 -> 3 that costs more.
    std::vector<store::EdgeRecord> extra(2);
    extra[0] = {21, 1, 1, 4, store::EdgeType::Corridor, {}, {}, 2.0, ""};
    extra[1] = {22, 1, 4, 3, store::EdgeType::Corridor, {}, {}, 2.0, ""};
    auto map = lineMap(3, policy(store::FailurePolicy::Kind::Replan), extra);
    store::NodeRecord n4;
    n4.id = 4;
    n4.mapId = 1;
    n4.name = "detour";
    n4.pose = {1.0, 2.0, 0.0};
    map.nodes.push_back(n4);
    Rig r(map, noLocalizationArrival());
    r.ex.launch({3});
    r.at(LocalizationState::AtNode, 1);
    r.step();
    QCOMPARE(r.ex.status().route, (std::vector<std::int64_t>{1, 2, 3}));
    r.progress(BehaviourProgress::Failed);
    r.step();
    r.step();
    QCOMPARE(r.state(), MissionState::Traversing);
    QCOMPARE(r.ex.status().route, (std::vector<std::int64_t>{1, 4, 3}));
    QCOMPARE(r.ex.status().replans, 1);
    QCOMPARE(r.factory->edgeCalls[21], 1);
  }

  void edgeThatNeverFinishesEndsInItsPolicyNotForever() {
    // A stack that never reports Done (a closed door): the edge timeout triggers the policy.
    MissionSettings s = noLocalizationArrival();
    s.edgeTimeout = 60.0;
    Rig r(lineMap(3, policy(store::FailurePolicy::Kind::Retry, 1)), s);
    r.ex.launch({3});
    r.at(LocalizationState::AtNode, 1);
    for (int i = 0; i < 20000 && !isTerminal(r.state()); ++i) r.step();
    QCOMPARE(r.state(), MissionState::Failed);
    // 2 attempts of 60 s each.
    QVERIFY2(r.time > 120.0 && r.time < 121.0, qPrintable(QString::number(r.time)));
    QVERIFY(r.logged("not done within 60"));
  }

  void blockedRobotStallsIntoThePolicy() {
    // The stack commands 0.3 m/s but the robot does not move (pushing a wall): after 3 s the
    // edge fails into its policy (abort here) and the stack is dropped (zero command).
    Rig r(lineMap(3, policy(store::FailurePolicy::Kind::Abort)), noLocalizationArrival());
    r.ex.launch({3});
    r.at(LocalizationState::AtNode, 1);
    r.step();
    const auto z0 = r.odom.z;
    double t0 = r.time;
    for (int i = 0; i < 100 && r.state() == MissionState::Traversing; ++i) {
      r.odom.z = z0;  // blocked: the odometry stays
      r.step();
    }
    QCOMPARE(r.state(), MissionState::Aborted);
    QVERIFY2(r.time - t0 >= 3.0 && r.time - t0 < 3.5, qPrintable(QString::number(r.time - t0)));
    QVERIFY(r.logged("stalled: edge 11 commanded 0.30 m/s for 3.0 s"));
    QVERIFY(!r.drive);

    // Control: the same stack on a robot that moves does not stall (the edge timeout is later).
    Rig moving(lineMap(3, policy(store::FailurePolicy::Kind::Abort)), noLocalizationArrival());
    moving.ex.launch({3});
    moving.at(LocalizationState::AtNode, 1);
    for (int i = 0; i < 100; ++i) moving.step();
    QCOMPARE(moving.state(), MissionState::Traversing);
    // Control: with the check off the blocked robot pushes on until the edge timeout.
    MissionSettings off = noLocalizationArrival();
    off.stallSeconds = 0;
    Rig pushing(lineMap(3, policy(store::FailurePolicy::Kind::Abort)), off);
    pushing.ex.launch({3});
    pushing.at(LocalizationState::AtNode, 1);
    for (int i = 0; i < 100; ++i) {
      pushing.odom.z = 0;
      pushing.step();
    }
    QCOMPARE(pushing.state(), MissionState::Traversing);
  }

  void missingStackIsAnEdgeFailure() {
    Rig r(lineMap(3, policy(store::FailurePolicy::Kind::Retry, 5)));
    r.factory->missing[11] = true;
    r.ex.launch({3});
    r.at(LocalizationState::AtNode, 1);
    r.step();
    QCOMPARE(r.state(), MissionState::Failed);  // bounded even within one step
    QCOMPARE(r.factory->edgeCalls[11], 6);
    QVERIFY(r.logged("no layer stack: no behaviour for edge in this test"));
  }

  void arbiterFaultIsAnEdgeFailure() {
    Rig r(lineMap(3, policy(store::FailurePolicy::Kind::Abort)), noLocalizationArrival());
    r.ex.launch({3});
    r.at(LocalizationState::AtNode, 1);
    r.step();
    r.step();
    r.decision.fault = "homing: non-finite command, stopping";
    r.step();
    QCOMPARE(r.state(), MissionState::Aborted);
    QVERIFY(r.logged("non-finite"));
  }

  void goalQueueRunsOneRunPerGoal() {
    std::vector<store::EdgeRecord> back(1);
    back[0] = {31, 1, 3, 1, store::EdgeType::Corridor, {}, {}, 1.0, ""};
    Rig r(lineMap(3, {}, back), noLocalizationArrival());
    r.ex.launch({2});
    r.ex.enqueue(1);
    r.at(LocalizationState::AtNode, 1);
    r.step();
    QCOMPARE(r.ex.status().goal, std::int64_t(2));
    r.progress(BehaviourProgress::Done);  // edge 1 -> 2
    r.step();
    r.step();
    r.progress(BehaviourProgress::Done);  // final homing at 2
    r.step();
    r.step();
    QCOMPARE(r.state(), MissionState::Done);
    r.step();
    // The next goal starts from the goal just reached, without localizing again.
    QCOMPARE(r.ex.status().goal, std::int64_t(1));
    QCOMPARE(r.state(), MissionState::Traversing);
    QCOMPARE(r.ex.status().route, (std::vector<std::int64_t>{2, 3, 1}));
    QCOMPARE(r.finished.size(), std::size_t(1));
    QVERIFY_THROWS_EXCEPTION(navigation::NavigationError, r.ex.launch({42}));
    QVERIFY_THROWS_EXCEPTION(navigation::NavigationError, r.ex.launch({}));
  }

  void registryStacksFollowTheSubsumptionOrder() {
    navigation::TopologicalGraph g(lineMap(3));
    RegistryBehaviourFactory f(g);
    navigation::RouteLeg corridor;
    corridor.from = 2;
    corridor.to = 3;
    corridor.behaviours = navigation::defaultBehaviours(store::EdgeType::Corridor);
    QCOMPARE(f.layersFor(corridor, store::NodeType::Corridor),
             (std::vector<std::string>{"turn_around", "obstacle_avoidance", "homing",
                                       "corridor_following"}));
    navigation::RouteLeg door = corridor;
    door.behaviours = navigation::defaultBehaviours(store::EdgeType::Door);
    QCOMPARE(f.layersFor(door, store::NodeType::Door),
             (std::vector<std::string>{"obstacle_avoidance", "door_passing"}));
    // Nothing registered (the state of main before the behaviours land): null with the names.
    auto none = f.edgeStack(door, store::NodeType::Door);
    QVERIFY(!none.arbiter);
    QVERIFY2(QString::fromStdString(none.reason).contains("door_passing") &&
                 QString::fromStdString(none.reason).contains("obstacle_avoidance"),
             none.reason.c_str());
    std::vector<BehaviourRequest> requests;
    for (const char* name : {"obstacle_avoidance", "door_passing", "homing"})
      f.add(name, [name, &requests](const BehaviourRequest& r) {
        requests.push_back(r);
        return std::make_shared<mission::testing::ScriptedBehaviour>(name);
      });
    auto stack = f.edgeStack(door, store::NodeType::Door);
    QVERIFY(stack.arbiter);
    QCOMPARE(stack.arbiter->layers().size(), std::size_t(2));
    QCOMPARE(stack.arbiter->layers()[0]->name(), std::string("obstacle_avoidance"));
    QCOMPARE(requests.back().target.id, std::int64_t(3));
    QVERIFY(!f.edgeStack(corridor, store::NodeType::Corridor).arbiter);  // lacks 2 layers
    auto homing = f.finalHomingStack(g.node(3));
    QVERIFY(homing.arbiter);
    QVERIFY(requests.back().finalHoming);
    QCOMPARE(homing.arbiter->layers()[1]->name(), std::string("homing"));
  }

  void unreachableGoalFails() {
    Rig r(lineMap(3));
    r.ex.launch({1});
    r.at(LocalizationState::AtNode, 3);  // no edge leaves node 3
    r.step();
    QCOMPARE(r.state(), MissionState::Failed);
    QVERIFY(r.logged("no route"));
  }
};

QTEST_GUILESS_MAIN(TestMissionExecutor)
#include "test_mission_executor.moc"
