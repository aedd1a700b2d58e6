// A rendered mission leg with the real behaviours (issue 7 "Missions"): the last leg of the
// docking demo route, "door 4" -> "docking station", taught by the scripted drive and run with
// the registration of app/common/mission_behaviours.h in the default world (sim-osg, lock-step,
// seed 1). With the homing layer always active on the leg, homing drives the robot into the
// docking room and the final homing docks with controller (a); its negative control maps the
// late features with the current joints and holds in the doorway. Teaching the leg twice stores
// every waypoint at the same pose. The leg with the registration's default wiring (homing
// engaged only on enough matches), its arrival, final errors and stored run are asserted by
// test_mission_route, whose route ends with this leg.
#include <QtTest>
#include <nlohmann/json.hpp>

#include "mission_demo.h"
#include "visnav/store/database.h"
#include "visnav/store/map_repository.h"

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
