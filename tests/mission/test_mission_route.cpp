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
#include <QtTest>
#include <nlohmann/json.hpp>

#include "mission_demo.h"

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
  }
};

QTEST_MAIN(TestMissionRoute)
#include "test_mission_route.moc"
