// Every mission run is stored with its numbers: rows in mission_runs (schema 4), written by
// MissionRunRecorder from the executor's FinishedRun; and the forward migration 3 -> 4 keeps the
// runs an older database has.

#include <QTemporaryDir>
#include <QtTest>

#include "chain_map.h"
#include "mission_doubles.h"
#include "visnav/mission/mission_executor.h"
#include "visnav/mission/mission_run_recorder.h"
#include "visnav/store/database.h"
#include "visnav/store/map_repository.h"
#include "visnav/store/migration.h"
#include "visnav/store/mission_repository.h"

using namespace visnav;
using namespace visnav::mission;
using navigation::BehaviourProgress;
using navigation::LocalizationState;

namespace {

std::int64_t count(store::Database& db, const std::string& sql) {
  auto st = db.prepare(sql);
  return st.step() ? st.columnInt64(0) : -1;
}

/// A map of three nodes 1.5 m apart with edges a -> b -> c.
std::int64_t makeMap(store::Database& db, std::vector<std::int64_t>& nodes) {
  return testing::makeChainMap(db, "floor", nodes);
}

/// Runs one mission to `goal` with scripted behaviours, storing it; `abortAfter` > 0 aborts.
std::int64_t runMission(store::Database& db, std::int64_t map, std::int64_t start,
                        std::int64_t goal, int abortAfter, MissionRunRecorder& rec) {
  auto factory = std::make_shared<testing::ScriptedFactory>();
  MissionExecutor ex(navigation::TopologicalGraph(store::MapRepository(db).graph(map)), factory);
  ex.launch({goal});
  auto loc = std::make_shared<navigation::LocalizationStatus>();
  loc->state = LocalizationState::AtNode;
  loc->node = start;
  loc->sequence = 1;
  std::int64_t runId = 0;
  navigation::ArbiterDecision decision;
  bool have = false;
  std::shared_ptr<navigation::SubsumptionArbiter> stack;
  geometry::RobotPose odom;
  double t = 100.0;
  for (int i = 0; i < 500; ++i) {
    t += 0.1;
    if (abortAfter > 0 && i == abortAfter) ex.abort();
    if (factory->last && i % 10 == 9) factory->last->progress = BehaviourProgress::Done;
    MissionInput in{t, odom, loc, have ? &decision : nullptr, false, 2.0 + 0.01 * i};
    auto cmd = ex.step(in);
    if (cmd.runStarted) runId = rec.begin(ex.graph(), ex.status().goal);
    if (cmd.stackChanged) {
      stack = cmd.stack;
      have = false;
    }
    if (cmd.drive && stack) {
      decision = stack->step({});
      have = true;
      odom.z += 0.02;
    }
    if (cmd.finished) {
      rec.finish(runId, *cmd.finished);
      return runId;
    }
  }
  return 0;
}

}  // namespace

class TestMissionStore : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  std::filesystem::path file(const char* name) { return (dir_.path() + "/" + name).toStdString(); }

 private slots:
  void runsAreStoredWithTheirNumbers() {
    const auto path = file("runs.db");
    auto db = store::Database::open(path);
    std::vector<std::int64_t> n;
    const auto map = makeMap(db, n);
    MissionRunRecorder rec(store::Database::open(path), map);

    const auto run1 = runMission(db, map, n[0], n[2], 0, rec);
    QVERIFY(run1 > 0);
    store::MissionRepository missions(db);
    QCOMPARE(missions.missions(map).size(), std::size_t(1));
    const auto mission = missions.missions(map)[0];
    QCOMPARE(mission.goalNode, n[2]);
    QCOMPARE(mission.name, std::string("to node " + std::to_string(n[2]) + " 'c'"));
    auto runs = missions.runs(mission.id);
    QCOMPARE(runs.size(), std::size_t(1));
    const auto& r = runs[0];
    QCOMPARE(r.outcome.value(), store::MissionOutcome::Succeeded);
    QVERIFY(r.endedAt.has_value());
    // 2 edges + final homing, each done on the 10th step: about 3 s and 30 steps of 2 cm.
    QVERIFY2(std::abs(r.numbers.durationSeconds.value() - 3.0) < 0.35,
             qPrintable(QString::number(*r.numbers.durationSeconds)));
    QVERIFY2(std::abs(r.numbers.distanceMetres.value() - 0.6) < 0.1,
             qPrintable(QString::number(*r.numbers.distanceMetres)));
    QVERIFY(std::abs(r.numbers.minTtcSeconds.value() - 2.01) < 0.011);
    QVERIFY(!r.numbers.finalLateralErrorMetres);  // nobody measured it (no simulator here)
    QVERIFY(!r.numbers.collisions);
    const auto log = QString::fromStdString(r.log);
    QVERIFY2(log.contains("traversing -> final homing") && log.contains("-> done"),
             qPrintable(log));
    QVERIFY(log.count('\n') >= 6);
    QCOMPARE(count(db,
                   "SELECT count(*) FROM mission_runs WHERE distance_m > 0 AND "
                   "duration_s > 0 AND outcome = 'succeeded'"),
             std::int64_t(1));

    // Ground truth added afterwards (as the CLI does from the SimulatorOracle).
    store::MissionRunNumbers gt;
    gt.finalLateralErrorMetres = 0.012;
    gt.finalHeadingErrorDegrees = 1.5;
    gt.collisions = 0;
    rec.addMeasuredNumbers(run1, gt);
    const auto after = missions.runs(mission.id)[0].numbers;
    QCOMPARE(after.finalLateralErrorMetres.value(), 0.012);
    QCOMPARE(after.finalHeadingErrorDegrees.value(), 1.5);
    QCOMPARE(after.collisions.value(), std::int64_t(0));
    QCOMPARE(after.distanceMetres, r.numbers.distanceMetres);    // kept
    QVERIFY(!after.alignmentObject && !after.alignmentErrorMm);  // no arm on this run
    // The gripper's alignment after arriving (schema 6), overlaid the same way.
    store::MissionRunNumbers aligned;
    aligned.alignmentObject = "cereal box";
    aligned.alignmentErrorMm = 0.25;
    aligned.alignmentErrorDeg = 0.05;
    rec.addMeasuredNumbers(run1, aligned);
    const auto withArm = missions.runs(mission.id)[0].numbers;
    QCOMPARE(withArm.alignmentObject.value(), std::string("cereal box"));
    QCOMPARE(withArm.alignmentErrorMm.value(), 0.25);
    QCOMPARE(withArm.alignmentErrorDeg.value(), 0.05);
    QCOMPARE(withArm.finalLateralErrorMetres.value(), 0.012);  // kept

    // Negative control: an aborted run is stored as aborted, shorter, under the same mission.
    const auto run2 = runMission(db, map, n[0], n[2], 5, rec);
    QVERIFY(run2 > run1);
    QCOMPARE(missions.missions(map).size(), std::size_t(1));
    runs = missions.runs(mission.id);
    QCOMPARE(runs.size(), std::size_t(2));
    QCOMPARE(runs[1].outcome.value(), store::MissionOutcome::Aborted);
    QVERIFY(*runs[1].numbers.durationSeconds < 1.0);
    QVERIFY(QString::fromStdString(runs[1].log).contains("operator abort"));
    QVERIFY_THROWS_EXCEPTION(store::StoreError, rec.addMeasuredNumbers(999, gt));
  }

  void aStartedRunIsARowBeforeItEnds() {
    const auto path = file("open.db");
    auto db = store::Database::open(path);
    std::vector<std::int64_t> n;
    const auto map = makeMap(db, n);
    MissionRunRecorder rec(store::Database::open(path), map);
    navigation::TopologicalGraph g(store::MapRepository(db).graph(map));
    const auto run = rec.begin(g, n[1]);
    QCOMPARE(count(db, "SELECT count(*) FROM mission_runs WHERE id = " + std::to_string(run) +
                           " AND ended_at IS NULL AND outcome IS NULL"),
             std::int64_t(1));
  }

  void migrationFromSchema3KeepsRuns() {
    const auto path = file("v3.db");
    auto v3 = store::schemaMigrations();
    v3.resize(3);
    {
      auto old = store::Database::open(path, store::OpenMode::CreateIfMissing, v3);
      std::vector<std::int64_t> n;
      const auto map = makeMap(old, n);
      store::MissionRepository m(old);
      const auto mission = m.createMission(map, "old", n[2]);
      const auto run = m.startRun(mission);
      m.appendLog(run, "before schema 4");
      m.finishRun(run, store::MissionOutcome::Failed);
      QCOMPARE(old.schemaVersion(), 3);
    }
    auto db = store::Database::open(path, store::OpenMode::MustExist);
    QCOMPARE(db.schemaVersion(), store::currentSchemaVersion());  // 3 -> 4 -> ... the newest
    QVERIFY(std::filesystem::exists(path.string() + ".v3.bak"));
    store::MissionRepository m(db);
    const auto runs = m.runs(m.missions(1).at(0).id);
    QCOMPARE(runs.size(), std::size_t(1));
    QCOMPARE(runs[0].log, std::string("before schema 4\n"));
    QCOMPARE(runs[0].numbers, store::MissionRunNumbers{});  // unknown, not zero
    store::MissionRunNumbers bad;
    bad.distanceMetres = -1.0;  // the schema refuses a negative distance
    QVERIFY_THROWS_EXCEPTION(store::StoreError, m.setRunNumbers(runs[0].id, bad));
  }
};

QTEST_GUILESS_MAIN(TestMissionStore)
#include "test_mission_store.moc"
