// The mission console offscreen against the simulator (wall clock, kinematics only): a short
// mission on a three-node map launched from the console, its progress watched, paused (the
// robot stops, progress holds), resumed and completed; the run appears in the past-runs table
// and as a row in the database. The behaviours are test-only doubles (the real ones are built
// on other branches) and a test double publishes localization at the first node.

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "chain_map.h"
#include "engine_bridge.h"
#include "gripper_step.h"
#include "mission_host.h"
#include "mission_panel.h"
#include "session.h"
#include "visnav/mission/mission_status.h"
#include "visnav/store/map_repository.h"
#include "visnav/store/mission_repository.h"
#include "visnav/store/view_repository.h"

using namespace visnav;

namespace {

/// Drives forward until the odometry has moved `metres` since its first step, then Done.
class DriveDistance : public navigation::Behaviour {
 public:
  explicit DriveDistance(double metres) : metres_(metres) {}
  std::string name() const override { return "homing"; }
  navigation::BehaviourOutput step(const navigation::BehaviourInput& in) override {
    if (!start_) start_ = in.odometry;
    navigation::BehaviourOutput o;
    o.active = true;
    const double d = geometry::distance(*start_, in.odometry);
    o.twist = {d < metres_ ? 0.25 : 0.0, 0.0};
    o.progress =
        d < metres_ ? navigation::BehaviourProgress::Running : navigation::BehaviourProgress::Done;
    o.reason = "test double: " + std::to_string(d) + " m";
    return o;
  }
  void reset() override { start_.reset(); }

 private:
  double metres_;
  std::optional<geometry::RobotPose> start_;
};

/// A layer that never claims the motors (stands in for obstacle avoidance and the others).
class Passive : public navigation::Behaviour {
 public:
  explicit Passive(std::string n) : n_(std::move(n)) {}
  std::string name() const override { return n_; }
  navigation::BehaviourOutput step(const navigation::BehaviourInput&) override {
    return {false, {}, std::nullopt, "test double: clear", {}};
  }

 private:
  std::string n_;
};

template <typename Pred>
bool waitFor(Pred pred, int ms) {
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < ms) {
    if (pred()) return true;
    QTest::qWait(20);
  }
  return pred();
}

/// The console on a three-node chain map against the simulator: a localization double at the
/// first node, DriveDistance for homing (`homing(finalHoming)` metres) and passive other layers.
struct ConsoleRig {
  QTemporaryDir dir;
  std::filesystem::path dbPath;
  std::int64_t mapId = 0, start = 0, n1 = 0, goal = 0;
  std::shared_ptr<app::MissionHost> host;
  std::unique_ptr<ui::EngineBridge> bridge;
  std::unique_ptr<ui::MissionPanel> panel;

  explicit ConsoleRig(std::function<double(bool)> homing) {
    dbPath = (dir.path() + "/console.db").toStdString();
    {
      auto db = store::Database::open(dbPath);
      std::vector<std::int64_t> n;
      mapId = mission::testing::makeChainMap(db, "console", n, 3, 0.4, false);
      start = n[0];
      n1 = n[1];
      goal = n[2];
    }
    app::SimSessionOptions so;
    so.render = false;
    so.realtime = true;
    so.seed = 5;
    auto session = app::openSimSession(so);
    host = std::make_shared<app::MissionHost>(*session.engine);
    app::MissionHost::addTask(host, *session.engine);
    // Localization double: the robot is at the first node.
    session.engine->addTask(
        "localization", std::chrono::milliseconds(200),
        [s = start, seq = std::uint64_t(0)](const engine::CycleContext& c) mutable {
          auto l = std::make_shared<navigation::LocalizationStatus>();
          l->state = navigation::LocalizationState::AtNode;
          l->node = s;
          l->sequence = ++seq;
          c.products.put<navigation::LocalizationStatus>("localization", std::move(l));
        });
    app::MissionSetup setup;
    {
      auto db = store::Database::open(dbPath);
      setup.map = store::MapRepository(db).graph(mapId);
    }
    auto factory = std::make_shared<mission::RegistryBehaviourFactory>(
        navigation::TopologicalGraph(setup.map));
    factory->add("homing", [homing](const mission::BehaviourRequest& r) {
      return std::make_shared<DriveDistance>(homing(r.finalHoming));
    });
    for (const char* n : {"turn_around", "obstacle_avoidance", "corridor_following"})
      factory->add(n,
                   [n](const mission::BehaviourRequest&) { return std::make_shared<Passive>(n); });
    setup.factory = factory;
    setup.database = dbPath;
    setup.settings.arriveOnLocalization = false;
    host->install(std::move(setup));

    bridge = std::make_unique<ui::EngineBridge>(std::move(session.engine));
    bridge->setMissionHost(host);
    panel = std::make_unique<ui::MissionPanel>(host);
    panel->resize(600, 700);
    panel->show();
    QObject::connect(bridge.get(), &ui::EngineBridge::telemetryUpdated, panel.get(),
                     &ui::MissionPanel::showTelemetry);
    panel->attachInstalled(dbPath, mapId);
    bridge->start();
  }
  ~ConsoleRig() {
    panel.reset();  // before the engine it watches
    bridge.reset();
  }
};

}  // namespace

class TestMissionConsole : public QObject {
  Q_OBJECT

 private slots:
  void launchWatchPauseResumeComplete() {
    ConsoleRig rig([](bool finalHoming) { return finalHoming ? 0.15 : 0.35; });
    auto& panel = *rig.panel;
    auto& bridge = *rig.bridge;
    const auto& dbPath = rig.dbPath;
    const auto mapId = rig.mapId, goal = rig.goal, n1 = rig.n1;

    QVERIFY(!panel.launchAction()->isEnabled());  // no goal yet
    panel.addGoal(goal, "node c");
    QVERIFY(panel.launchAction()->isEnabled());
    panel.launchAction()->trigger();
    auto state = [&panel] { return panel.stateLabel()->text(); };
    QVERIFY2(waitFor([&] { return state().contains("traversing"); }, 5000), qPrintable(state()));
    QVERIFY2(waitFor([&] { return panel.routeProgress()->value() > 100; }, 5000),
             qPrintable(QString::number(panel.routeProgress()->value())));
    // The subsumption view lights the holding layer.
    QVERIFY(waitFor(
        [&] {
          for (int i = 0; i < panel.layerList()->count(); ++i)
            if (panel.layerList()->item(i)->text().startsWith("homing") &&
                panel.layerList()->item(i)->background().color().isValid() &&
                panel.layerList()->item(i)->background().style() != Qt::NoBrush)
              return true;
          return false;
        },
        3000));

    QVERIFY(panel.pauseAction()->isEnabled());
    panel.pauseAction()->trigger();
    QVERIFY2(waitFor([&] { return state().contains("paused"); }, 3000), qPrintable(state()));
    QTest::qWait(600);  // the dead-man stops the base
    const auto z0 = bridge.snapshot()->odometry.pose.z;
    const int progress0 = panel.routeProgress()->value();
    QTest::qWait(1500);
    // Negative control for "completes": while paused nothing moves and the mission does not end.
    QVERIFY2(std::abs(bridge.snapshot()->odometry.pose.z - z0) < 0.01,
             qPrintable(QString::number(bridge.snapshot()->odometry.pose.z - z0)));
    QCOMPARE(panel.routeProgress()->value(), progress0);
    QVERIFY(state().contains("paused"));
    QVERIFY(panel.resumeAction()->isEnabled());

    panel.resumeAction()->trigger();
    QVERIFY2(waitFor([&] { return state().startsWith("done"); }, 20000), qPrintable(state()));
    QCOMPARE(panel.routeProgress()->value(), 1000);
    QVERIFY(panel.runLog()->toPlainText().contains("operator pause"));
    QVERIFY(panel.runLog()->toPlainText().contains("operator resume"));
    QVERIFY(waitFor([&] { return panel.runsTable()->rowCount() == 1; }, 3000));
    QCOMPARE(panel.runsTable()->item(0, 2)->text(), QString("arrived"));
    QVERIFY(panel.runsTable()->item(0, 4)->text().toDouble() > 0.5);  // distance m

    // The operator's relocalization from the console reaches the executor (its log line comes
    // back through telemetry); a node of no map is refused with its number.
    QVERIFY(panel.relocalizeHereAction()->isEnabled());
    panel.relocalizeAt(n1, "node b");
    QVERIFY2(
        waitFor([&] { return panel.runLog()->toPlainText().contains("the robot is at"); }, 3000),
        qPrintable(panel.runLog()->toPlainText()));
    panel.relocalizeHereAction()->trigger();
    QVERIFY(waitFor(
        [&] { return panel.runLog()->toPlainText().contains("operator: relocalize here"); }, 3000));
    panel.relocalizeAt(987654, "nowhere");
    QVERIFY(panel.runLog()->toPlainText().contains("relocalize refused"));
    QVERIFY(panel.runLog()->toPlainText().contains("987654"));

    auto db = store::Database::open(dbPath);
    store::MissionRepository repo(db);
    const auto runs = repo.runs(repo.missions(mapId).at(0).id);
    QCOMPARE(runs.size(), std::size_t(1));
    QCOMPARE(runs[0].outcome.value(), store::MissionOutcome::Succeeded);
    QVERIFY(*runs[0].numbers.distanceMetres > 0.5);
    QVERIFY(*runs[0].numbers.durationSeconds > 2.0);  // includes the pause

    // No arm on this run: the Gripper column says so; once an alignment is stored with the run
    // (mobile manipulation, schema 6), the past runs show the object and the final errors.
    QCOMPARE(panel.runsTable()->horizontalHeaderItem(8)->text(), QString("Gripper"));
    QCOMPARE(panel.runsTable()->item(0, 8)->text(), QString("—"));
    store::MissionRunNumbers aligned = runs[0].numbers;
    aligned.alignmentObject = "cereal box";
    aligned.alignmentErrorMm = 0.147;
    aligned.alignmentErrorDeg = 0.031;
    repo.setRunNumbers(runs[0].id, aligned);
    panel.reloadRuns();
    QCOMPARE(panel.runsTable()->item(0, 8)->text(), QString("cereal box 0.15 mm 0.03°"));
  }

  // Mobile manipulation from the console (issue 8 item 7): the products taught where the robot
  // stands, a mission that ends there aligns the gripper (the line in the log, the numbers in
  // the store); negative control: a mission that ends 0.4 m away is marked failed.
  void teachProductsThenAlignAfterArriving() {
    auto drive = std::make_shared<double>(0.0);  // the doubles finish where they start
    ConsoleRig rig([drive](bool) { return *drive; });
    auto& panel = *rig.panel;
    auto* align = panel.alignWithBox();
    auto* teach = panel.teachProductsButton();
    QCOMPARE(align->count(), 1);  // "no gripper step" only: nothing taught yet
    QVERIFY(!align->isEnabled());
    // Simulation: the telemetry carries the ground truth, so teaching is offered.
    QVERIFY(waitFor([&] { return teach->isEnabled(); }, 3000));

    // Stopped while it trains: nothing is stored.
    QTest::mouseClick(teach, Qt::LeftButton);
    QVERIFY(waitFor([&] { return panel.gripperProgress()->value() > 0; }, 10000));
    QTest::mouseClick(teach, Qt::LeftButton);
    QVERIFY(waitFor([&] { return !panel.gripperStep()->busy(); }, 10000));
    QVERIFY2(panel.runLog()->toPlainText().contains("nothing was stored"),
             qPrintable(panel.runLog()->toPlainText()));
    QCOMPARE(align->count(), 1);
    {
      auto db = store::Database::open(rig.dbPath);
      QVERIFY(store::ViewRepository(db).objectSets(rig.mapId).empty());
    }

    QElapsedTimer clock;
    clock.start();
    QTest::mouseClick(teach, Qt::LeftButton);
    QVERIFY(panel.gripperStep()->busy());
    QCOMPARE(teach->text(), QString("Stop teaching"));
    QVERIFY(waitFor([&] { return panel.gripperProgress()->maximum() > 0; }, 10000));
    QVERIFY2(waitFor([&] { return !panel.gripperStep()->busy(); }, 150000),
             qPrintable(panel.runLog()->toPlainText()));
    qInfo("teaching the products took %.1f s", clock.elapsed() / 1000.0);
    QCOMPARE(align->count(), 3);
    QCOMPARE(align->itemData(1).toString(), QString("cereal box"));
    QCOMPARE(align->itemData(2).toString(), QString("tea box"));
    QVERIFY(panel.runLog()->toPlainText().contains("taught product 'tea box'"));

    // Arrive where the products were taught: the gripper aligns.
    align->setCurrentIndex(1);
    panel.addGoal(rig.goal, "node c");
    panel.launchAction()->trigger();
    auto log = [&panel] { return panel.runLog()->toPlainText(); };
    QVERIFY2(
        waitFor([&] { return log().contains("aligned the gripper with 'cereal box'"); }, 30000),
        qPrintable(log()));
    QVERIFY(waitFor([&] { return !panel.gripperStep()->busy(); }, 5000));
    QVERIFY2(panel.stateLabel()->text().contains("gripper aligned"),
             qPrintable(panel.stateLabel()->text()));
    auto db = store::Database::open(rig.dbPath);
    store::MissionRepository repo(db);
    auto runs = repo.runs(repo.missions(rig.mapId).at(0).id);
    QCOMPARE(runs.size(), std::size_t(1));
    QCOMPARE(runs[0].outcome.value(), store::MissionOutcome::Succeeded);
    QCOMPARE(runs[0].numbers.alignmentObject.value_or(""), std::string("cereal box"));
    QVERIFY2(runs[0].numbers.alignmentErrorMm.value_or(99) <= 1.0, runs[0].log.c_str());
    QVERIFY2(runs[0].numbers.alignmentErrorDeg.value_or(99) <= 0.2, runs[0].log.c_str());
    QVERIFY(QString::fromStdString(runs[0].log).contains("aligned the gripper"));
    QVERIFY(waitFor([&] { return panel.runsTable()->rowCount() == 1; }, 3000));
    QVERIFY2(panel.runsTable()->item(0, 8)->text().startsWith("cereal box 0."),
             qPrintable(panel.runsTable()->item(0, 8)->text()));
    QVERIFY(align->isEnabled() && panel.launchAction()->isEnabled() == false);  // queue empty

    // Negative control: the mission ends 0.4 m past the workcell; the arm cannot align and the
    // run is failed in the store.
    *drive = 0.2;
    panel.addGoal(rig.goal, "node c");
    panel.launchAction()->trigger();
    QVERIFY2(
        waitFor([&] { return log().contains("align gripper with 'cereal box' failed"); }, 30000),
        qPrintable(log()));
    QVERIFY(waitFor([&] { return !panel.gripperStep()->busy(); }, 5000));
    runs = repo.runs(repo.missions(rig.mapId).at(0).id);
    QCOMPARE(runs.size(), std::size_t(2));
    QCOMPARE(runs[1].outcome.value(), store::MissionOutcome::Failed);
    QCOMPARE(runs[1].numbers.alignmentObject.value_or(""), std::string("cereal box"));
    QVERIFY(!runs[1].numbers.alignmentErrorMm);  // the arm never reached a view
    QVERIFY(waitFor([&] { return panel.runsTable()->item(0, 2)->text() == "failed"; }, 3000));
    QVERIFY2(panel.stateLabel()->text().contains("gripper not aligned"),
             qPrintable(panel.stateLabel()->text()));

    // Hardware (telemetry without simulator ground truth): neither control is offered.
    QVERIFY(teach->isEnabled() && align->isEnabled());
    QObject::disconnect(rig.bridge.get(), nullptr, &panel, nullptr);
    auto hardware = std::make_shared<engine::Telemetry>(*rig.bridge->snapshot());
    hardware->groundTruth.reset();
    panel.showTelemetry(hardware);
    QVERIFY(!teach->isEnabled());
    QVERIFY(teach->toolTip().contains("Simulation only"));
    QVERIFY(!align->isEnabled());
    qInfo().noquote() << panel.stateLabel()->text() << "\n" << log();
  }
};

QTEST_MAIN(TestMissionConsole)
#include "test_mission_console.moc"
