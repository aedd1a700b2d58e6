// Mobile manipulation's step "align the gripper with object O" (issue 8 item 7) on the
// projected-feature camera, without the mission (test_mission_route runs it after a docking
// mission): the katana5 on the robot's top plate, the products' reference views it captures,
// recognition of the product on the table by the localization rule of sec. 3.1, and ORVS from
// the look pose to the pre-grasp view from docking errors of the size the docking bench measures.
// Negative controls: joint replay without vision misses by the docking error; the tea box (which
// shares the cereal box's logo) and an empty table are refused by name, the arm never moving.
#include <QtTest>
#include <cmath>
#include <optional>
#include <random>

#include "cost_model_training.h"
#include "object_alignment.h"

using namespace visnav;

namespace {

constexpr double kDeg = M_PI / 180.0;

struct Workcell {
  bench::ViewGraphScenario cereal;
  bench::CostModelTraining training;
  viewgraph::ReferenceViewGraph graph;
  std::vector<bench::KnownObject> known;
};

/// Docking errors like the docking mission bench's arrivals (<= 2.3 mm lateral there, 0.57 deg;
/// the forward error is larger, about 1 cm): seeded, up to 2 cm and 1 deg here.
geometry::RobotPose dockingError(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> d(-0.02, 0.02), a(-1.0, 1.0);
  return {d(rng), d(rng), a(rng) * kDeg};
}

}  // namespace

class TestObjectAlignment : public QObject {
  Q_OBJECT
  std::optional<Workcell> w_;

  bench::AlignmentResult align(const geometry::RobotPose& robot, const std::string& onTable) {
    const auto docked = bench::dockedScenario(w_->cereal.camera, robot, onTable);
    return bench::alignGripper("cereal box", docked, w_->known, w_->graph,
                               w_->training.withCriteria, w_->cereal.goal);
  }

 private slots:
  void initTestCase() {
    Workcell w;
    w.cereal = bench::workcellScenario("cereal box");
    bench::CostModelTrainingOptions o;
    o.runs.runs = 120;  // fewer than the demo's 200: the test checks the step, not the model
    w.training = bench::trainCostModel(w.cereal, o);
    w.graph = bench::viewGraph(w.cereal, w.training.withCriteria);
    for (const char* name : bench::kWorkcellObjects)
      w.known.push_back({name, bench::workcellScenario(name).views});
    const auto& range = w.training.withCriteria.ranges().max;
    qInfo(
        "cereal box: %zu views, %zu edges; cost model r %.3f on held-out runs (%d of %d runs "
        "converged), error ranges %.3f %.3f %.3f %.3f %.3f %.3f",
        w.graph.size(), w.graph.edges().size(), w.training.scoreWith.rTest,
        w.training.stats.converged, w.training.stats.runs, range[0], range[1], range[2], range[3],
        range[4], range[5]);
    w_ = std::move(w);
  }

  void viewsAreTheArmsOwn() {
    const auto& s = w_->cereal;
    QVERIFY2(s.views.size() >= 50, qPrintable(QString::number(s.views.size())));
    QVERIFY(s.goal >= 0);
    QCOMPARE(s.views[std::size_t(s.goal)].name, std::string("pre-grasp"));
    // The pre-grasp view looks straight down on the box from 15 cm above its centre.
    const auto& goal = *s.views[std::size_t(s.goal)].pose;
    const Eigen::Vector3d axis = goal.linear().col(2);
    QVERIFY2(axis.dot(-Eigen::Vector3d::UnitZ()) > std::cos(0.1 * kDeg),
             qPrintable(QString::number(std::acos(-axis.z()) / kDeg)));
    const Eigen::Vector3d centre = s.scene.centre;
    QVERIFY(std::abs(goal.translation().z() - centre.z() - 0.15) < 1e-3);
    QVERIFY((goal.translation() - centre).head<2>().norm() < 1e-3);
    // The graph connects the look pose's neighbourhood with the goal.
    const auto plan = viewgraph::planToGoal(w_->graph, s.goal);
    int reachable = 0;
    for (int v = 0; v < int(w_->graph.size()); ++v) reachable += plan.reachable(v) ? 1 : 0;
    QCOMPARE(reachable, int(w_->graph.size()));
  }

  void recognisesTheProductOnTheTable() {
    const auto share = [](const bench::ObjectRecognition& r, const std::string& name) {
      for (const auto& [n, s] : r.similarity)
        if (n == name) return s;
      return -1.0;
    };
    const auto look = [&](const std::string& onTable) {
      const auto d = bench::dockedScenario(w_->cereal.camera, {}, onTable);
      sim::ProjectedFeatureCamera camera(d.camera, d.scene, d.noise, 3);
      const auto r = bench::recogniseObject(bench::viewImage(camera.view(d.start)), w_->known);
      qInfo("%s on the table: recognised '%s' (%s)", onTable.empty() ? "nothing" : onTable.c_str(),
            r.recognised.c_str(), r.describe().c_str());
      return r;
    };
    const auto cereal = look("cereal box");
    QCOMPARE(cereal.recognised, std::string("cereal box"));
    QVERIFY(share(cereal, "cereal box") > 0.9);
    const auto tea = look("tea box");
    QCOMPARE(tea.recognised, std::string("tea box"));
    // The shared logo: on the tea box's image the cereal box's views match a fifth of the
    // features, enough that "some of O's features are in view" would accept the wrong box.
    QVERIFY2(share(tea, "cereal box") > 0.1 && share(tea, "cereal box") < 0.3,
             tea.describe().c_str());
    QCOMPARE(look("").recognised, std::string());
  }

  void alignsFromDockingErrors() {
    for (const std::uint64_t seed : {1, 2}) {
      const auto robot = dockingError(seed);
      const auto r = align(robot, "cereal box");
      const auto replay = bench::preGraspJointReplay(robot);
      qInfo(
          "docked %.1f mm lateral, %.1f mm forward, %.2f deg: %s in %d iterations, %d switches, "
          "%.3f mm %.3f deg; joint replay %.1f mm %.2f deg %s",
          1000 * robot.x, 1000 * robot.z, robot.theta / kDeg, r.aligned ? "aligned" : "NOT aligned",
          r.servo.iterations, r.servo.switches, r.finalErrorMm, r.finalErrorDeg,
          1000 * replay.translationNorm(), replay.angle() / kDeg, r.failure.c_str());
      std::string route;
      for (const int v : r.servo.sequence) route += " > " + w_->graph.view(v).name;
      qInfo("  route%s (most entries into one view: %d)", route.c_str(), r.servo.maxEntries);
      QVERIFY2(r.aligned, r.failure.c_str());
      QVERIFY2(r.finalErrorMm <= 1.0 && r.finalErrorDeg <= 0.2,
               qPrintable(QString("%1 mm %2 deg").arg(r.finalErrorMm).arg(r.finalErrorDeg)));
      QVERIFY(r.servo.switches >= 1);    // global: the look pose's reference is not the goal
      QVERIFY(r.servo.maxEntries <= 2);  // no view re-entered more than once
      // Negative control: without vision the docking error stays in the gripper's pose.
      QVERIFY2(1000 * replay.translationNorm() > 5.0,
               qPrintable(QString::number(1000 * replay.translationNorm())));
    }
  }

  void wrongOrNoProductIsRefused() {
    for (const std::string table : {"tea box", ""}) {
      const auto r = align(dockingError(1), table);
      qInfo("%s: %s", table.empty() ? "empty table" : table.c_str(), r.failure.c_str());
      QVERIFY(!r.aligned);
      QVERIFY(r.servo.sequence.empty());  // never servoed
      QCOMPARE(r.servo.iterationsRun, 0);
      QVERIFY2(QString::fromStdString(r.failure).contains("'cereal box' not recognised"),
               r.failure.c_str());
      QVERIFY(QString::fromStdString(r.failure).contains(table.empty() ? "no known object"
                                                                       : "'tea box'"));
    }
  }
};

QTEST_APPLESS_MAIN(TestObjectAlignment)
#include "test_object_alignment.moc"
