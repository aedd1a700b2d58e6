// Fault injection into a running mission (issue 10, docs/safety.md): the engine on the wall clock
// with the fault devices of core/faults, the mission task (app/common) with test-double
// behaviours driving edge 1 of a three-node map, a localization double, and the runs stored in a
// real database. A camera that freezes mid-mission stops the robot within 100 ms and pauses the
// mission with an event in the stored run; it resumes only after the camera is back AND the
// operator confirms. Odometry that jumps or goes stale stops the robot and relocalizes. A
// read-only database stops the robot with a message naming the database and writes nothing.
// Each with a negative control.

#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <mutex>
#include <thread>

#include "../mission/chain_map.h"
#include "../mission/mission_doubles.h"
#include "mission_host.h"
#include "visnav/engine/engine.h"
#include "visnav/faults/fault_devices.h"
#include "visnav/faults/wall_wait.h"
#include "visnav/store/map_repository.h"

using namespace visnav;
using namespace visnav::faults;
using namespace std::chrono_literals;
using mission::MissionState;
using MsD = std::chrono::duration<double, std::milli>;

namespace {

std::int64_t count(store::Database& db, const std::string& sql) {
  auto st = db.prepare(sql);
  return st.step() ? st.columnInt64(0) : -1;
}

std::string text(store::Database& db, const std::string& sql) {
  auto st = db.prepare(sql);
  return st.step() ? st.columnText(0) : std::string("<no row>");
}

int occurrences(const std::string& haystack, const std::string& needle) {
  int n = 0;
  for (auto p = haystack.find(needle); p != std::string::npos; p = haystack.find(needle, p + 1))
    ++n;
  return n;
}

/// A wall-clock engine with fault devices running missions on nodes a -> b -> c (1.5 m apart).
struct MissionRig {
  QTemporaryDir dir;
  std::filesystem::path db;
  std::vector<std::int64_t> nodes;
  std::shared_ptr<FaultBase> base = std::make_shared<FaultBase>();
  std::shared_ptr<FaultCamera> camera = std::make_shared<FaultCamera>("camera-front");
  std::unique_ptr<engine::Engine> engine;
  std::shared_ptr<app::MissionHost> host;
  std::atomic<std::int64_t> seenNode{0};
  std::mutex injectMutex;
  std::function<void(store::Database&)> inject;  ///< run once on the engine thread

  explicit MissionRig(engine::EngineConfig cfg, mission::MissionSettings ms = {}) {
    db = (dir.path() + "/missions.visnav").toStdString();
    std::int64_t mapId = 0;
    {
      auto d = store::Database::open(db);
      mapId = mission::testing::makeChainMap(d, "floor", nodes);
    }
    seenNode = nodes[0];
    engine::DeviceSet d;
    d.base = base;
    d.cameras.push_back(camera);
    engine = std::make_unique<engine::Engine>(cfg, std::make_shared<hardware::WallClock>(),
                                              std::move(d));
    host = std::make_shared<app::MissionHost>(*engine);
    app::MissionHost::addTask(host, *engine);
    // Localization double: the robot is recognised at `seenNode`, a new result every 200 ms.
    engine->addTask("localization", 200ms,
                    [this, seq = std::uint64_t(0)](const engine::CycleContext& c) mutable {
                      auto l = std::make_shared<navigation::LocalizationStatus>();
                      l->state = navigation::LocalizationState::AtNode;
                      l->node = seenNode.load();
                      l->sequence = ++seq;
                      c.products.put<navigation::LocalizationStatus>("localization", std::move(l));
                    });
    engine->addTask("inject", 0ns, [this](const engine::CycleContext&) {
      std::function<void(store::Database&)> f;
      {
        std::lock_guard lock(injectMutex);
        f.swap(inject);
      }
      if (f) f(host->mission()->recorder()->database());
    });
    app::MissionSetup setup;
    {
      auto d = store::Database::open(db);
      setup.map = store::MapRepository(d).graph(mapId);
    }
    setup.factory = std::make_shared<mission::testing::ScriptedFactory>();
    setup.database = db;
    setup.settings = ms;
    setup.settings.arriveOnLocalization = false;  // stays on edge 1 until the test ends it
    setup.settings.edgeTimeout = 1000.0;
    host->install(std::move(setup));
  }
  ~MissionRig() { engine->stop(); }

  std::shared_ptr<const mission::MissionStatus> status() const {
    return engine->telemetry()->products.get<mission::MissionStatus>(app::kMissionProduct);
  }
  MissionState state() const {
    const auto s = status();
    return s ? s->state : MissionState::Idle;
  }
  int logged(const std::string& what) const {
    const auto s = status();
    int n = 0;
    if (s)
      for (const auto& e : s->events) n += e.text.find(what) != std::string::npos ? 1 : 0;
    return n;
  }
  bool traversingAndMoving() const { return state() == MissionState::Traversing && moving(*base); }
  /// Commands with v != 0 the base received at or after `since`.
  int motionSince(Steady::time_point since) {
    int n = 0;
    for (const auto& e : base->log()) n += e.wall >= since && e.cmd.v != 0.0 ? 1 : 0;
    return n;
  }
  /// Wall ms from `since` to the first zero command the base received after it (-1: none).
  double stopMs(Steady::time_point since) {
    const auto z = base->firstZeroAfter(since);
    return z ? MsD(z->wall - since).count() : -1.0;
  }
  void launch() {
    host->mission()->launch({nodes[2]});
    QVERIFY2(waitFor([&] { return traversingAndMoving(); }), "the mission never drove");
  }
  /// Abort, wait until the run is stored, return its log.
  std::string abortAndReadLog() {
    host->mission()->abort("test over");
    if (!waitFor([&] {
          return state() == MissionState::Aborted && !host->mission()->storedRuns().empty();
        }))
      return "<not stored>";
    auto d = store::Database::open(db, store::OpenMode::MustExist);
    return text(d, "SELECT log FROM mission_runs ORDER BY id DESC LIMIT 1");
  }
};

engine::EngineConfig wallConfig() {
  engine::EngineConfig cfg;
  cfg.cameraDeadline = 50ms;  // the 100 ms bound needs a deadline below ~90 ms (docs/safety.md)
  return cfg;
}

}  // namespace

class TestMissionFaultStops : public QObject {
  Q_OBJECT

 private slots:
  void frozenCameraPausesTheMissionUntilBackAndConfirmed() {
    MissionRig rig(wallConfig());
    rig.engine->start();
    rig.launch();
    const int injections = 5;
    std::vector<double> stops, pauses;
    for (int i = 0; i < injections; ++i) {
      QVERIFY2(waitFor([&] { return rig.traversingAndMoving(); }), "not driving before a freeze");
      rig.camera->freezeNextGrab();
      const auto frozenAt = rig.camera->waitFrozen();
      QVERIFY(waitFor([&] { return rig.state() == MissionState::Paused; }, 2000ms, 1ms));
      pauses.push_back(MsD(Steady::now() - frozenAt).count());
      stops.push_back(rig.stopMs(frozenAt));
      QVERIFY2(stops.back() >= 0.0 && stops.back() <= 100.0,
               qPrintable(QString("injection %1: stop after %2 ms").arg(i).arg(stops.back())));
      const auto st = rig.status();
      QVERIFY2(QString::fromStdString(st->reason)
                   .contains("safe stop: camera-front: grab missed its deadline"),
               st->reason.c_str());
      QCOMPARE(st->interrupted, MissionState::Traversing);
      QCOMPARE(st->events.back().level, mission::EventLevel::Fault);

      // The operator confirms while the camera is still frozen: refused by the engine, so the
      // mission stays paused.
      const int refusedBefore = rig.logged("resume refused");
      rig.host->mission()->resume();
      QVERIFY(waitFor([&] { return rig.logged("resume refused") > refusedBefore; }));
      QVERIFY(
          QString::fromStdString(rig.engine->telemetry()->stopReason).contains("cannot resume"));
      QCOMPARE(rig.state(), MissionState::Paused);

      // Negative control: the camera comes back, nobody confirms: nothing resumes by itself.
      rig.camera->thaw();
      std::this_thread::sleep_for(600ms);
      QCOMPARE(rig.state(), MissionState::Paused);
      QCOMPARE(rig.motionSince(frozenAt), 0);

      // Camera back and the operator confirms: the same leg drives on.
      rig.host->mission()->resume();
      QVERIFY(waitFor([&] { return rig.traversingAndMoving(); }));
      QCOMPARE(rig.status()->leg, 0);
      QCOMPARE(rig.status()->edgeAttempt, 1);
    }
    std::sort(stops.begin(), stops.end());
    std::sort(pauses.begin(), pauses.end());
    qInfo(
        "frozen camera mid-mission, %d injections: base stopped %.1f-%.1f ms after the freeze, "
        "mission paused %.1f-%.1f ms after it",
        injections, stops.front(), stops.back(), pauses.front(), pauses.back());
    // The pause is stored in the run's log.
    const auto log = rig.abortAndReadLog();
    QCOMPARE(occurrences(log, "safe stop: camera-front: grab missed its deadline"), injections);
    QCOMPARE(occurrences(log, "resume refused"), injections);
  }

  void odometryJumpStopsAndRelocalizes() {
    MissionRig rig(wallConfig());  // the engine's own jump check: 0.5 m
    rig.engine->start();
    rig.launch();
    rig.seenNode = rig.nodes[1];  // where relocalization will find the robot
    const auto jumpAt = Steady::now();
    rig.base->jump(1.0);
    QVERIFY(waitFor([&] { return rig.logged("relocalized") > 0; }));
    const double ms = rig.stopMs(jumpAt);
    QVERIFY2(ms >= 0.0 && ms <= 100.0, qPrintable(QString::number(ms)));
    QVERIFY(rig.logged("odometry jumped 1.0") == 1);
    QVERIFY(rig.logged("stop and relocalize") == 1);
    // Relocalized at b: the route starts there; the engine's latched stop still holds it.
    QVERIFY(waitFor([&] { return rig.state() == MissionState::Paused; }));
    QCOMPARE(rig.status()->route.front(), rig.nodes[1]);
    QCOMPARE(rig.motionSince(jumpAt), 0);
    rig.host->mission()->resume();
    QVERIFY(waitFor([&] { return rig.traversingAndMoving(); }));
    qInfo("odometry jump of 1 m mid-mission: base stopped after %.1f ms, relocalized at b", ms);
    const auto log = rig.abortAndReadLog();
    QVERIFY2(log.find("odometry jumped") != std::string::npos, log.c_str());
    QVERIFY(log.find("relocalized") != std::string::npos);
  }

  void missionAloneStopsOnAJumpOverItsThreshold_data() {
    QTest::addColumn<double>("limit");
    QTest::newRow("limit 0.3 m: a 0.4 m jump is a fault") << 0.3;
    QTest::newRow("limit 0.5 m: negative control") << 0.5;
  }
  void missionAloneStopsOnAJumpOverItsThreshold() {
    // The engine's jump check off: the mission's configurable threshold alone decides.
    QFETCH(double, limit);
    auto cfg = wallConfig();
    cfg.odometryJumpMetres = 0.0;
    mission::MissionSettings ms;
    ms.odometryJumpMetres = limit;
    MissionRig rig(cfg, ms);
    rig.engine->start();
    rig.launch();
    rig.seenNode = rig.nodes[1];
    std::this_thread::sleep_for(300ms);  // normal odometry (3 cm per mission step): no fault
    QCOMPARE(rig.logged("odometry"), 0);
    const auto jumpAt = Steady::now();
    rig.base->jump(0.4);
    if (limit < 0.4) {
      QVERIFY(waitFor([&] { return rig.logged("relocalized") > 0; }));
      const double ms = rig.stopMs(jumpAt);
      // The mission checks at its own rate (10 Hz) and stops with a zero command at once.
      QVERIFY2(ms >= 0.0 && ms <= 100.0 + 40.0, qPrintable(QString::number(ms)));
      QVERIFY(rig.logged("odometry jumped 0.4") == 1);
      // No engine latch: it drives on by itself after relocalizing, from b.
      QVERIFY(waitFor([&] { return rig.traversingAndMoving(); }));
      QCOMPARE(rig.status()->route.front(), rig.nodes[1]);
      qInfo("0.4 m jump, mission limit 0.3 m: zero command after %.1f ms", ms);
    } else {
      std::this_thread::sleep_for(500ms);
      QCOMPARE(rig.logged("odometry"), 0);
      QCOMPARE(rig.state(), MissionState::Traversing);
      QVERIFY(moving(*rig.base));
    }
  }

  void staleOdometryStopsAndRelocalizes() {
    auto cfg = wallConfig();
    cfg.odometrySilence = 300ms;
    mission::MissionSettings ms;
    ms.odometryStaleSeconds = 0.5;
    MissionRig rig(cfg, ms);
    rig.engine->start();
    rig.launch();
    const auto staleAt = Steady::now();
    rig.base->setStale(true);
    QVERIFY(waitFor([&] { return rig.logged("odometry stale") > 0; }));
    const double ms0 = rig.stopMs(staleAt);
    QVERIFY2(ms0 >= 0.0 && ms0 <= 300.0 + 100.0, qPrintable(QString::number(ms0)));
    // First the engine's stop pauses the mission, then its own check relocalizes it.
    QVERIFY(rig.logged("safe stop: base: readOdometry delivered no new reading") == 1);
    QVERIFY(waitFor([&] { return rig.logged("relocalized") > 0; }));
    QVERIFY(waitFor([&] { return rig.state() == MissionState::Paused; }));
    QCOMPARE(rig.motionSince(rig.base->firstZeroAfter(staleAt)->wall), 0);  // stopped since
    // Confirming while still stale is refused; fresh odometry + confirmation drives on.
    const int refused = rig.logged("resume refused");
    rig.host->mission()->resume();
    QVERIFY(waitFor([&] { return rig.logged("resume refused") > refused; }));
    rig.base->setStale(false);
    rig.host->mission()->resume();
    QVERIFY(waitFor([&] { return rig.traversingAndMoving(); }));
    qInfo("stale odometry mid-mission: base stopped after %.1f ms", ms0);
  }

  void readOnlyDatabaseStopsAndWritesNothing_data() {
    QTest::addColumn<bool>("readOnly");
    QTest::newRow("read-only") << true;
    QTest::newRow("writable: negative control") << false;
  }
  void readOnlyDatabaseStopsAndWritesNothing() {
    QFETCH(bool, readOnly);
    MissionRig rig(wallConfig());
    if (readOnly) rig.host->mission()->recorder()->database().exec("PRAGMA query_only = 1");
    rig.engine->start();
    QVERIFY(waitFor([&] { return rig.status() != nullptr; }));
    const auto launchedAt = Steady::now();
    rig.host->mission()->launch({rig.nodes[2]});
    if (readOnly) {
      QVERIFY(waitFor([&] { return rig.state() == MissionState::Paused; }));
      const auto t = rig.engine->telemetry();
      const QString why = QString::fromStdString(t->stopReason);
      QVERIFY(t->safeStop);
      QVERIFY2(why.contains("mission run not stored"), qPrintable(why));
      QVERIFY2(why.contains(QString::fromStdString(rig.db.string())), qPrintable(why));
      QVERIFY2(why.contains("readonly") || why.contains("read-only"), qPrintable(why));
      QVERIFY(QString::fromStdString(rig.status()->storeError).contains(rig.dir.path()));
      QVERIFY(rig.logged("robot stopped") >= 1);  // a fault event and the transition to paused
      std::this_thread::sleep_for(500ms);
      QCOMPARE(rig.motionSince(launchedAt), 0);  // it never drove
      QCOMPARE(rig.state(), MissionState::Paused);
      qInfo("read-only database: %s", qPrintable(why));
    } else {
      QVERIFY(waitFor([&] { return rig.traversingAndMoving(); }));
    }
    rig.engine->stop();
    auto d = store::Database::open(rig.db, store::OpenMode::MustExist);
    QCOMPARE(count(d, "SELECT count(*) FROM mission_runs"), readOnly ? 0 : 1);
    QCOMPARE(count(d, "SELECT count(*) FROM missions"), readOnly ? 0 : 1);
    QCOMPARE(text(d, "PRAGMA integrity_check"), std::string("ok"));
  }

  void databaseFailingMidMissionKeepsTheRunUnfinished_data() {
    QTest::addColumn<bool>("diskFull");
    QTest::newRow("read-only") << false;
    QTest::newRow("disk full (max_page_count)") << true;
  }
  void databaseFailingMidMissionKeepsTheRunUnfinished() {
    // The run's row exists (written at its start); the end (log, numbers, outcome) cannot be
    // written: none of it is, the robot stops, and the message names the database. A full disk:
    // the file may not grow by a page, and the end's log (a 6000-character abort reason) needs
    // new pages.
    QFETCH(bool, diskFull);
    MissionRig rig(wallConfig());
    rig.engine->start();
    rig.launch();
    {
      std::lock_guard lock(rig.injectMutex);
      if (diskFull)
        rig.inject = [](store::Database& db) {
          db.exec("PRAGMA max_page_count = " + std::to_string(count(db, "PRAGMA page_count")));
        };
      else
        rig.inject = [](store::Database& db) { db.exec("PRAGMA query_only = 1"); };
    }
    std::this_thread::sleep_for(100ms);
    rig.host->mission()->abort("test over: " + std::string(6000, 'x'));
    QVERIFY(waitFor([&] { return rig.engine->telemetry()->safeStop; }));
    const QString why = QString::fromStdString(rig.engine->telemetry()->stopReason);
    QVERIFY2(why.contains(diskFull ? "full" : "readonly"), qPrintable(why.left(300)));
    QVERIFY2(why.contains("mission run not stored"), qPrintable(why.left(300)));
    QVERIFY2(why.contains(QString::fromStdString(rig.db.string())), qPrintable(why.left(300)));
    QVERIFY(waitFor([&] { return !moving(*rig.base); }));
    rig.engine->stop();
    auto d = store::Database::open(rig.db, store::OpenMode::MustExist);
    QCOMPARE(count(d, "SELECT count(*) FROM mission_runs"), 1);
    QCOMPARE(count(d,
                   "SELECT count(*) FROM mission_runs WHERE ended_at IS NULL AND outcome IS "
                   "NULL AND log = '' AND duration_s IS NULL"),
             1);
    QCOMPARE(text(d, "PRAGMA integrity_check"), std::string("ok"));
    qInfo("%s: %s", diskFull ? "disk full" : "read-only", qPrintable(why.left(200)));
  }
};

QTEST_GUILESS_MAIN(TestMissionFaultStops)
#include "test_mission_fault_stops.moc"
