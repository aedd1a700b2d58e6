// Fault handling of the mission executor (issue 10, docs/safety.md) on scripted inputs: the
// engine's safe stop pauses a driving mission, which resumes only once the stop is cleared and
// the operator confirms; odometry that jumps or goes stale stops the robot and relocalizes
// (Lost); a fault reported from outside (runs not stored) pauses with its reason. Each with a
// negative control. The wall-clock version with the engine and fault devices is
// tests/reliability test_mission_faults.

#include <QtTest>

#include "mission_doubles.h"
#include "visnav/mission/mission_executor.h"

using namespace visnav;
using namespace visnav::mission;
using mission::testing::lineMap;
using mission::testing::ScriptedFactory;
using navigation::LocalizationState;

namespace {

/// Plays the engine at 10 Hz: steps the handed-out stack while it may drive, moves odometry
/// forward at 0.3 m/s while driving, stamps it with the clock unless `stale`.
struct Rig {
  explicit Rig(MissionSettings s = {})
      : factory(std::make_shared<ScriptedFactory>()),
        ex(navigation::TopologicalGraph(lineMap(3)), factory, s) {}

  void at(LocalizationState state, std::int64_t node) {
    auto l = std::make_shared<navigation::LocalizationStatus>();
    l->state = state;
    l->node = node;
    l->sequence = ++sequence;
    loc = l;
  }
  MissionCommand step() {
    time += 0.1;
    if (!stale) stamp = time;
    MissionInput in;
    in.time = time;
    in.odometry = odom;
    in.odometryStamp = stamp;
    in.localization = loc;
    in.decision = haveDecision ? &decision : nullptr;
    in.safeStop = safeStop;
    auto cmd = ex.step(in);
    if (cmd.stackChanged) {
      stack = cmd.stack;
      haveDecision = false;
    }
    drive = cmd.drive;
    if (cmd.relocalize) ++relocalizeRequests;
    if (drive && stack) {
      decision = stack->step({});
      haveDecision = true;
      odom.z += 0.03;
    }
    return cmd;
  }
  /// Launched towards node 3 and driving on edge 1 (from node 1).
  void traversing() {
    ex.launch({3});
    at(LocalizationState::AtNode, 1);
    step();
    QCOMPARE(state(), MissionState::Traversing);
    QVERIFY(drive);
    for (int i = 0; i < 5; ++i) step();
  }
  MissionState state() const { return ex.status().state; }
  /// The first event containing `text`, or null.
  const MissionEvent* logged(const QString& text) const {
    for (const auto& e : ex.status().events)
      if (QString::fromStdString(e.text).contains(text)) return &e;
    return nullptr;
  }

  std::shared_ptr<ScriptedFactory> factory;
  MissionExecutor ex;
  double time = 0.0, stamp = 0.0;
  bool stale = false;
  geometry::RobotPose odom;
  std::shared_ptr<const navigation::LocalizationStatus> loc;
  std::uint64_t sequence = 0;
  navigation::ArbiterDecision decision;
  bool haveDecision = false;
  std::string safeStop;
  std::shared_ptr<navigation::SubsumptionArbiter> stack;
  bool drive = false;
  int relocalizeRequests = 0;
};

}  // namespace

class TestMissionFaults : public QObject {
  Q_OBJECT

 private slots:
  void safeStopPausesAndResumesOnlyWhenClearedAndConfirmed() {
    Rig r;
    r.traversing();
    const auto stackBefore = r.stack;
    r.safeStop = "camera-front: grab missed its deadline of 50 ms (device blocked)";
    r.step();
    QCOMPARE(r.state(), MissionState::Paused);
    QCOMPARE(r.ex.status().interrupted, MissionState::Traversing);
    QVERIFY(!r.drive);
    const auto* e = r.logged("safe stop: camera-front: grab missed its deadline");
    QVERIFY(e);
    QCOMPARE(e->level, EventLevel::Fault);
    // Confirming while the fault persists is refused.
    r.ex.resume();
    r.step();
    QCOMPARE(r.state(), MissionState::Paused);
    QVERIFY(r.logged("resume refused: the safe stop is still latched (camera-front"));
    // Negative control: the camera returns (the engine's stop cleared), but without the
    // operator the mission stays paused.
    r.safeStop.clear();
    for (int i = 0; i < 50; ++i) {
      r.step();
      QCOMPARE(r.state(), MissionState::Paused);
      QVERIFY(!r.drive);
    }
    r.ex.resume();
    r.step();
    QCOMPARE(r.state(), MissionState::Traversing);
    QVERIFY(r.drive);
    QCOMPARE(r.ex.status().leg, 0);
    QVERIFY(r.stack == stackBefore);  // the same layer stack, its memory kept
  }

  void safeStopWhileAlreadyPausedDoesNotRepause() {
    Rig r;
    r.traversing();
    r.ex.pause();
    r.step();
    QCOMPARE(r.state(), MissionState::Paused);
    r.safeStop = "base: readOdometry missed its deadline";
    r.step();
    QCOMPARE(r.state(), MissionState::Paused);
    QVERIFY(!r.logged("safe stop"));
    r.ex.resume();
    r.step();
    QCOMPARE(r.state(), MissionState::Paused);  // refused while latched
    r.safeStop.clear();
    r.ex.resume();
    r.step();
    QCOMPARE(r.state(), MissionState::Traversing);
  }

  void odometryJumpStopsAndRelocalizes() {
    Rig r;
    r.traversing();
    const double before = r.ex.status().numbers.distanceMetres;
    r.odom.x += 1.0;  // a jump of 1 m between two samples
    r.step();
    QCOMPARE(r.state(), MissionState::Lost);
    QCOMPARE(r.ex.status().interrupted, MissionState::Traversing);
    QVERIFY(!r.drive);
    QCOMPARE(r.relocalizeRequests, 1);
    const auto* e = r.logged("odometry jumped 1.000 m between two samples (limit 0.500 m)");
    QVERIFY(e);
    QCOMPARE(e->level, EventLevel::Fault);
    QVERIFY(r.logged("stop and relocalize"));
    // The jump is not travelled distance.
    QVERIFY(r.ex.status().numbers.distanceMetres - before < 0.05);
    // Relocalized at node 2: plans from there and drives on.
    r.at(LocalizationState::AtNode, 2);
    r.step();
    QCOMPARE(r.state(), MissionState::Traversing);
    QCOMPARE(r.ex.status().route, (std::vector<std::int64_t>{2, 3}));
    QVERIFY(r.drive);
  }

  void odometryBelowTheJumpLimitIsNormal() {
    // Negative control: 400 steps of normal driving and a 0.4 m step (limit 0.5) are no fault;
    // a configured limit of 0.2 m makes the same 0.4 m step one.
    for (double limit : {0.5, 0.2}) {
      MissionSettings s;
      s.edgeTimeout = 1000.0;
      s.odometryJumpMetres = limit;
      Rig r(s);
      r.traversing();
      for (int i = 0; i < 400; ++i) r.step();
      QCOMPARE(r.state(), MissionState::Traversing);
      QCOMPARE(r.relocalizeRequests, 0);
      r.odom.x += 0.4;
      r.step();
      QCOMPARE(r.state(), limit > 0.4 ? MissionState::Traversing : MissionState::Lost);
    }
  }

  void odometryHeadingJumpStops() {
    Rig r;
    r.traversing();
    r.odom.theta = 3.0;  // 3 rad in one sample (limit 1 rad)
    r.step();
    QCOMPARE(r.state(), MissionState::Lost);
    QVERIFY(r.logged("odometry heading jumped 3.000 rad"));
  }

  void staleOdometryStopsAndRelocalizesOnce() {
    Rig r;
    r.traversing();
    r.stale = true;
    int steps = 0;
    while (r.state() == MissionState::Traversing && steps < 50) {
      r.step();
      ++steps;
    }
    QCOMPARE(r.state(), MissionState::Lost);
    // Stale for more than 1 s (the limit): the 10th or 11th step without a new stamp (the
    // clock's sum of 0.1 s steps may pass 1.0 at the 10th).
    QVERIFY2(steps == 10 || steps == 11, qPrintable(QString::number(steps)));
    QVERIFY(r.logged("odometry stale: no new sample for 1."));
    QVERIFY(r.logged("s (limit 1.00 s): stop and relocalize"));
    QCOMPARE(r.relocalizeRequests, 1);
    // Relocalized while the odometry is still stale: one reaction per stale episode, so it
    // drives on (the engine's own watchdog holds the base meanwhile) instead of looping.
    r.at(LocalizationState::AtNode, 1);
    r.step();
    QCOMPARE(r.state(), MissionState::Traversing);
    for (int i = 0; i < 20; ++i) r.step();
    QCOMPARE(r.state(), MissionState::Traversing);
    // The stamp advances again, then stalls again: a new episode, a new stop.
    r.stale = false;
    r.step();
    r.stale = true;
    for (int i = 0; i < 12; ++i) r.step();
    QCOMPARE(r.state(), MissionState::Lost);
  }

  void advancingOdometryIsNotStale() {
    // Negative control: stamps advancing every step never make it stale; checks off (0) never
    // fault even when stale.
    Rig r;
    r.traversing();
    for (int i = 0; i < 100; ++i) r.step();
    QCOMPARE(r.state(), MissionState::Traversing);
    MissionSettings off;
    off.odometryStaleSeconds = 0.0;
    Rig o(off);
    o.traversing();
    o.stale = true;
    for (int i = 0; i < 100; ++i) o.step();
    QCOMPARE(o.state(), MissionState::Traversing);
  }

  void jumpWhileSafeStoppedRelocalizesThenWaitsForTheOperator() {
    // The engine latches its own stop for the same jump: the mission relocalizes first, then
    // stays paused until the engine's stop is cleared and the operator confirms.
    Rig r;
    r.traversing();
    r.odom.x += 1.0;
    r.safeStop = "base: odometry jumped 1.000000 m between two reads (limit 0.500000 m)";
    r.step();
    QCOMPARE(r.state(), MissionState::Lost);
    r.at(LocalizationState::AtNode, 2);
    r.step();  // relocalized -> planning -> traversing
    r.step();  // the engine's stop is still latched
    QCOMPARE(r.state(), MissionState::Paused);
    QVERIFY(!r.drive);
    r.safeStop.clear();
    r.ex.resume();
    r.step();
    QCOMPARE(r.state(), MissionState::Traversing);
    QVERIFY(r.drive);
  }

  void reportedFaultPausesWithItsReason() {
    Rig r;
    r.traversing();
    r.ex.reportFault("mission run not stored in database 'x.visnav': read-only; robot stopped");
    r.step();
    QCOMPARE(r.state(), MissionState::Paused);
    QVERIFY(!r.drive);
    const auto* e = r.logged("mission run not stored in database 'x.visnav'");
    QVERIFY(e);
    QCOMPARE(e->level, EventLevel::Fault);
    r.ex.resume();
    r.step();
    QCOMPARE(r.state(), MissionState::Traversing);
  }
};

QTEST_GUILESS_MAIN(TestMissionFaults)
#include "test_mission_faults.moc"
