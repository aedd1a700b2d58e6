// The whole docking route of issue 7 rendered (sim-osg, lock-step, seed 1): taught by the
// scripted drive from room 0 through door 0, up the corridor (z 2, 9, 16), through door 4 to the
// docking station, then run from the seed's start (-0.37 m, -10.9 deg off "room 0") with the
// registered behaviours of app/common/mission_behaviours.h. Asserts arrival over all six edges,
// the final errors against ground truth (SimulatorOracle through runMissionDemo: 2 cm,
// 2 deg), no collision, and that the layers the route needs held the motors: door passing (two
// doors), corridor centering (whose wall fits keep the course frame on the corridor) and docking
// with controller (a). Each piece has its negative control where it is tested alone:
// test_corridor_centering (the frame left alone stays 0.86 m / 8.8 deg off), test_docking (a
// short start without the back-off loses the template), test_taught_course, test_arrival_gate.
//
// Mobile manipulation (issue 8 item 7) rides on the same run: the workcell's products are taught
// with the route, and after docking the arm aligns its gripper with the cereal box (<= 1 mm,
// 0.2 deg against the pre-grasp view, ground truth), stored with the run. On the same docked
// pose the step fails, by name, with the tea box or nothing on the table (the negative controls;
// test_object_alignment has the rest).
//
// Bad input to the scripted teach (a blocked drive, an unknown waypoint, a backwards pair, a world
// that does not load) is refused by name and leaves the database's maps as they were.
#include <QtTest>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app_paths.h"
#include "gripper_alignment.h"
#include "mission_demo.h"
#include "visnav/geometry/robot_pose.h"
#include "visnav/store/map_repository.h"
#include "visnav/store/mission_repository.h"

using namespace visnav;

class TestMissionRoute : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

 private slots:
  void dockingRouteArrives() {
    QVERIFY(dir_.isValid());
    app::MissionDemoOptions o;
    o.missionTimeLimit = 300.0;
    o.session.seed = 1;
    o.alignObject = "cereal box";
    const auto taught = app::teachMissionDemo(o, dir_.filePath("route.db").toStdString());
    QCOMPARE(taught.names.size(), std::size_t(7));
    const auto r = app::runMissionDemo(o, taught);
    qInfo().noquote() << QString::fromStdString(app::missionDemoSummary(r));
    QCOMPARE(r.at("outcome").get<std::string>(), std::string("arrived"));
    QCOMPARE(r.at("edges_done").get<int>(), 6);
    const double lateral = r.at("final_lateral_error_m").get<double>();
    const double heading = r.at("final_heading_error_deg").get<double>();
    QVERIFY2(lateral <= 0.02, std::to_string(lateral).c_str());
    QVERIFY2(heading <= 2.0, std::to_string(heading).c_str());
    QCOMPARE(r.at("collisions").get<std::uint64_t>(), std::uint64_t(0));
    const auto& held = r.at("layer_seconds");
    for (const char* layer : {"door passing", "corridor centering", "docking"})
      QVERIFY2(held.value(layer, 0.0) > 2.0, (std::string(layer) + ": " + held.dump()).c_str());
    QVERIFY2(r.at("distance_true_m").get<double>() > 20.0, r.dump().c_str());

    // The gripper, after docking.
    const auto& a = r.at("alignment");
    QCOMPARE(a.at("outcome").get<std::string>(), std::string("aligned"));
    QCOMPARE(a.at("recognised").get<std::string>(), std::string("cereal box"));
    QVERIFY2(a.at("final_error_mm").get<double>() <= 1.0, a.dump().c_str());
    QVERIFY2(a.at("final_error_deg").get<double>() <= 0.2, a.dump().c_str());
    QVERIFY2(a.at("views").size() >= 2 && a.at("views").back() == "pre-grasp", a.dump().c_str());
    auto db = store::Database::open(taught.database, store::OpenMode::MustExist);
    // Both products stored with the workcell's placement (what the mission console offers).
    QCOMPARE(app::workcellObjects(db, taught.mapId),
             (std::vector<std::string>{"cereal box", "tea box"}));
    store::MissionRepository missions(db);
    const auto runs = missions.runs(missions.missions(taught.mapId).at(0).id);
    QCOMPARE(runs.size(), std::size_t(1));
    QCOMPARE(runs[0].numbers.alignmentObject.value_or(""), std::string("cereal box"));
    QVERIFY(std::abs(runs[0].numbers.alignmentErrorMm.value_or(-1) -
                     a.at("final_error_mm").get<double>()) < 1e-9);
    QVERIFY(runs[0].outcome == store::MissionOutcome::Succeeded);
    // The run's numbers, as the mission console shows them.
    QCOMPARE(runs[0].numbers.finalLateralErrorMetres.value_or(-1.0), lateral);
    QCOMPARE(runs[0].numbers.collisions.value_or(-1), std::int64_t(0));
    QVERIFY(runs[0].numbers.distanceMetres.value_or(0.0) > 20.0);
    QVERIFY(QString::fromStdString(runs[0].log).contains("aligned the gripper with 'cereal box'"));

    // Negative controls on the same docked pose: the other product, and nothing, on the table.
    const auto& offset = a.at("docked_offset");
    const geometry::RobotPose docked{offset.at("lateral_m").get<double>(),
                                     offset.at("forward_m").get<double>(),
                                     offset.at("heading_deg").get<double>() * M_PI / 180.0};
    for (const char* table : {"tea box", "none"}) {
      const auto wrong = app::alignGripperStep(db, taught.mapId, {"cereal box", table, 1}, docked);
      qInfo("%s on the table: %s", table, app::gripperAlignmentLine(wrong).c_str());
      QCOMPARE(wrong.at("outcome").get<std::string>(), std::string("failed"));
      QVERIFY(wrong.at("final_error_mm").is_null());  // the arm never moved
      const auto reason = QString::fromStdString(wrong.at("reason").get<std::string>());
      QVERIFY2(reason.contains("'cereal box' not recognised") &&
                   reason.contains(table == std::string("none") ? "no known object" : "'tea box'"),
               qPrintable(reason));
    }
  }

  // A route the scripted operator cannot drive (a crate across the corridor 0.9 m ahead of the
  // spawn) is refused, naming the waypoint it was driving to, and leaves no half-taught map.
  void blockedTeachDriveIsRefusedByName() {
    auto world = nlohmann::json::parse(std::ifstream(app::defaultWorldFile()));
    world["texture_dir"] =
        (app::defaultWorldFile().parent_path() / world["texture_dir"].get<std::string>())
            .lexically_normal()
            .string();
    world["boxes"].push_back({{"name", "crate across the corridor"},
                              {"centre", {0.0, 1.2}},
                              {"size", {2.4, 0.3}},
                              {"height", 1.0},
                              {"material", {0.5, 0.4, 0.3}}});
    const auto file = dir_.filePath("blocked.json").toStdString();
    std::ofstream(file) << world.dump();
    app::MissionDemoOptions o;
    o.session.world = file;
    const auto db = dir_.filePath("blocked.db").toStdString();
    QString error;
    try {
      app::teachMissionDemo(o, db);
    } catch (const std::exception& e) {
      error = QString::fromUtf8(e.what());
    }
    qInfo().noquote() << error;
    QVERIFY2(error.contains("scripted drive to waypoint 'room 0': the robot hit something"),
             qPrintable(error));
    QVERIFY2(error.contains("was not kept"), qPrintable(error));
    auto d = store::Database::open(db, store::OpenMode::MustExist);
    QVERIFY(store::MapRepository(d).listMaps().empty());
  }

  void badRouteOrWorldKeepsNoMap() {
    // A map the user already has in the database, which no failed teach may touch.
    const auto db = dir_.filePath("kept.db").toStdString();
    std::int64_t kept = 0;
    {
      auto d = store::Database::open(db);
      kept = store::MapRepository(d).createMap("my map", "taught by hand");
    }
    const auto refused = [&](app::MissionDemoOptions o) {
      try {
        app::teachMissionDemo(o, db);
      } catch (const std::exception& e) {
        return QString::fromUtf8(e.what());
      }
      return QString();
    };
    app::MissionDemoOptions unknown;
    unknown.from = "corridor z 3";
    const auto e1 = refused(unknown);
    QVERIFY2(e1.contains("no waypoint 'corridor z 3' on the route"), qPrintable(e1));
    app::MissionDemoOptions backwards;
    backwards.from = "corridor z 9", backwards.to = "door 0";
    const auto e2 = refused(backwards);
    QVERIFY2(e2.contains("'door 0' is not after the start 'corridor z 9'"), qPrintable(e2));
    app::MissionDemoOptions noWorld;
    noWorld.session.world = dir_.filePath("no such world.json").toStdString();
    const auto e3 = refused(noWorld);
    QVERIFY2(e3.contains("no such world.json"), qPrintable(e3));
    auto d = store::Database::open(db, store::OpenMode::MustExist);
    const auto maps = store::MapRepository(d).listMaps();
    QCOMPARE(int(maps.size()), 1);
    QCOMPARE(maps.front().id, kept);
  }
};

QTEST_MAIN(TestMissionRoute)
#include "test_mission_route.moc"
