// A rendered mission with the real behaviours (issue 7 "Missions"): the last leg of the docking
// demo route, "door 4" -> "docking station", taught by the scripted drive and run with the
// registration of app/common/mission_behaviours.h in the default world (sim-osg, lock-step,
// seed 1): constant velocity drives into the docking room below the homing layer (the station's
// taught pan-tilt view has too few features to home on), localization recognises the goal, and
// the final homing docks with controller (a) on the station's four markers. Asserts arrival, the
// final lateral and heading errors against ground truth (SimulatorOracle, through
// runMissionDemo: the 2 cm and 2 deg), no collision, and the run stored with its
// numbers. With the homing layer always active on the leg, homing drives into the room; its
// negative control maps the late features with the current joints and holds in the doorway.
#include <QtTest>
#include <nlohmann/json.hpp>

#include "mission_demo.h"
#include "visnav/store/database.h"
#include "visnav/store/map_repository.h"
#include "visnav/store/mission_repository.h"

using namespace visnav;

class TestMissionRender : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  app::MissionDemoOptions options_;
  app::TaughtDemoRoute taught_;

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    options_.from = "door 4";
    options_.to = "docking station";
    options_.missionTimeLimit = 150.0;
    options_.session.seed = 1;
    taught_ = app::teachMissionDemo(options_, dir_.filePath("mission.db").toStdString());
    QCOMPARE(taught_.names, (std::vector<std::string>{"door 4", "docking station"}));
  }

  void dockingLegArrives() {
    const auto r = app::runMissionDemo(options_, taught_);
    qInfo().noquote() << QString::fromStdString(app::missionDemoSummary(r));
    QCOMPARE(r.at("outcome").get<std::string>(), std::string("arrived"));
    QCOMPARE(r.at("edges_done").get<int>(), 1);
    const double lateral = r.at("final_lateral_error_m").get<double>();
    const double heading = r.at("final_heading_error_deg").get<double>();
    QVERIFY2(lateral <= 0.02, std::to_string(lateral).c_str());
    QVERIFY2(heading <= 2.0, std::to_string(heading).c_str());
    QCOMPARE(r.at("collisions").get<std::uint64_t>(), std::uint64_t(0));
    // It drove into the room (about 3 m), not a short cut, and the final homing docked.
    QVERIFY2(r.at("distance_true_m").get<double>() > 2.0, r.dump().c_str());
    QVERIFY2(r.at("layer_seconds").contains("docking"), r.at("layer_seconds").dump().c_str());
    // The run is stored with its outcome and numbers.
    QVERIFY(r.at("stored").get<bool>());
    auto db = store::Database::open(taught_.database, store::OpenMode::MustExist);
    store::MissionRepository missions(db);
    std::optional<store::MissionRunRecord> run;
    for (const auto& m : missions.missions(taught_.mapId))
      for (const auto& x : missions.runs(m.id))
        if (x.id == r.at("run_id").get<std::int64_t>()) run = x;
    QVERIFY(run.has_value());
    QVERIFY(run->outcome == store::MissionOutcome::Succeeded);
    QVERIFY(run->numbers.finalLateralErrorMetres.has_value());
    QCOMPARE(*run->numbers.finalLateralErrorMetres, lateral);
    QCOMPARE(run->numbers.collisions.value_or(-1), std::int64_t(0));
    QVERIFY(run->numbers.distanceMetres.value_or(0.0) > 2.0);
  }

  // Homing always active on the leg, from the doorway on 20-60 of the view's 606 features:
  // with the features mapped by the joints of their own image it drives the robot into the
  // room and the final homing docks; with the joints of the current cycle (the negative control:
  // features 0.5 s old, the gaze and the base moved since) it wanders in the doorway.
  void homingAlwaysActiveNeedsTheFeaturesOwnJoints() {
    auto o = options_;
    o.engageMatches = 0;        // homing claims the motors from the first step
    o.missionTimeLimit = 20.0;  // 20 s tell the two apart
    const auto r = app::runMissionDemo(o, taught_);
    qInfo().noquote() << QString::fromStdString(app::missionDemoSummary(r));
    QVERIFY2(r.at("distance_true_m").get<double>() > 1.5, r.dump().c_str());
    QVERIFY2(r.at("layer_seconds").value("visual homing", 0.0) > 5.0,
             r.at("layer_seconds").dump().c_str());
    QCOMPARE(r.at("collisions").get<int>(), 0);

    o.homingCompensateAge = false;
    const auto stale = app::runMissionDemo(o, taught_);
    qInfo().noquote() << QString::fromStdString(app::missionDemoSummary(stale));
    // It wanders in the doorway (0.78 m of odometry in 20 s, measured) and never reaches the
    // final homing, where the compensated run docks after 9 s of homing.
    QVERIFY(stale.at("outcome").get<std::string>() != "arrived");
    QVERIFY2(stale.at("distance_true_m").get<double>() < 1.2, stale.dump().c_str());
    QCOMPARE(stale.at("layer_seconds").value("docking", 0.0), 0.0);
    QVERIFY2(r.at("layer_seconds").value("docking", 0.0) > 5.0,
             r.at("layer_seconds").dump().c_str());
  }

  // Lock-step with one seed gives one map: teaching the leg again stores every waypoint at the
  // same odometry pose, to the last bit. The scripted drive waits for each capture with the
  // clock held (TeachSession::awaitCapture); when it polled instead, the wait took as many
  // cycles as the machine needed for extraction and commit, each cycle drew the odometry's
  // noise, and two runs of one build stored "docking station" 1.3 cm apart (measured).
  void teachingIsRepeatable() {
    const auto again = app::teachMissionDemo(options_, dir_.filePath("again.db").toStdString());
    QCOMPARE(again.names, taught_.names);
    QCOMPARE(again.truths.size(), taught_.truths.size());
    auto first = store::Database::open(taught_.database, store::OpenMode::MustExist);
    auto second = store::Database::open(again.database, store::OpenMode::MustExist);
    const auto a = store::MapRepository(first).graph(taught_.mapId);
    const auto b = store::MapRepository(second).graph(again.mapId);
    QCOMPARE(a.nodes.size(), b.nodes.size());
    for (std::size_t i = 0; i < a.nodes.size(); ++i) {
      qInfo("%s: odometry (%.9f, %.9f, %.9f) and (%.9f, %.9f, %.9f)", a.nodes[i].name.c_str(),
            a.nodes[i].pose.x, a.nodes[i].pose.z, a.nodes[i].pose.theta, b.nodes[i].pose.x,
            b.nodes[i].pose.z, b.nodes[i].pose.theta);
      QCOMPARE(b.nodes[i].name, a.nodes[i].name);
      QVERIFY(b.nodes[i].pose == a.nodes[i].pose);
    }
    for (std::size_t i = 0; i < again.truths.size(); ++i) {
      QCOMPARE(again.truths[i].x, taught_.truths[i].x);
      QCOMPARE(again.truths[i].z, taught_.truths[i].z);
      QCOMPARE(again.truths[i].theta, taught_.truths[i].theta);
    }
  }
};

QTEST_GUILESS_MAIN(TestMissionRender)
#include "test_mission_render.moc"
