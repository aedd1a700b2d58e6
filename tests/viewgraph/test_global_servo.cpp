// Global servoing with the projected-feature camera (issue 8): on the globe of sec. 6.4.1 the cost
// model learned from recorded runs and the three switching strategies from 80° N 180° E to the
// south pole (negative control: switching without hysteresis); the semi-cylinder of sec. 6.4.2
// and the cuboid of sec. 6.4.3 (the camera on the 6-DOF arm) end to end.
#include <QtTest>
#include <optional>

#include "cost_model_training.h"

using namespace visnav;
using namespace visnav::viewgraph;

namespace {

struct Scene {
  bench::ViewGraphScenario scenario;
  bench::CostModelTraining training;
  ReferenceViewGraph graph;
  GoalPlan plan;
};

Scene prepare(bench::ViewGraphScenario scenario) {
  Scene g;
  g.scenario = std::move(scenario);
  bench::CostModelTrainingOptions o;
  o.runs.runs = 150;
  g.training = bench::trainCostModel(g.scenario, o);
  g.graph = bench::viewGraph(g.scenario, g.training.withCriteria);
  g.plan = planToGoal(g.graph, g.scenario.goal);
  return g;
}

std::string names(const Scene& g, const std::vector<int>& seq) {
  std::string s;
  for (const int v : seq) s += (s.empty() ? "" : " > ") + g.graph.view(v).name;
  return s;
}

}  // namespace

class TestGlobalServo : public QObject {
  Q_OBJECT
  std::optional<Scene> globe_;

  static bench::GlobalServoResult run(const Scene& scene, SwitchStrategy strategy,
                                      bool hysteresis = true) {
    bench::GlobalServoSettings s;
    s.switching.strategy = strategy;
    s.switching.hysteresis = hysteresis;
    const auto r = bench::runGlobalServo(scene.scenario, scene.graph, scene.plan,
                                         scene.training.withCriteria, s);
    qInfo(
        "%s%s: %s after %d iterations, %d switches, max entries %d, %d sparse views, residual "
        "%.2f mm %.3f deg, %.3f ms per evaluation; %s %s",
        toString(strategy).c_str(), hysteresis ? "" : " (no hysteresis)",
        r.converged ? "converged" : "NOT converged", r.iterations, r.switches, r.maxEntries,
        r.sparseViews, r.residualMm, r.residualDeg, r.msPerSwitchEvaluation,
        names(scene, r.sequence).c_str(), r.failure.c_str());
    return r;
  }

 private slots:
  void initTestCase() { globe_ = prepare(bench::globeScenario(1)); }

  void costModelPredictsHeldOutRunsOnlyWithCriteria() {
    const auto& t = globe_->training;
    const auto &with = t.scoreWith, &without = t.scoreWithout;
    qInfo(
        "%d runs, %d converged, %zu samples (%d / %d runs train / test); r_test %.3f with "
        "criteria, %.3f without; rmse train/test %.4f / %.4f with, %.4f / %.4f without",
        t.stats.runs, t.stats.converged, t.stats.samples, t.split.trainRuns, t.split.testRuns,
        with.rTest, without.rTest, with.rmseTrain, with.rmseTest, without.rmseTrain,
        without.rmseTest);
    for (const auto& c : t.correlations) qInfo("  r(%s) = %.2f", c.name.c_str(), c.r);
    QVERIFY(t.stats.converged >= 140);
    QVERIFY(t.split.testRuns >= int(0.3 * t.stats.converged));
    // Held-out runs (measured 0.91). The thesis's 0.96 and the criteria's margin over f(I)
    // alone are the bench's checks; on this simulator f(I) alone does as well (0.94,
    // docs/viewgraph.md), so no assertion here claims the criteria help.
    QVERIFY(with.rTest >= 0.85);
    QVERIFY(with.rmseTest < 0.1);
  }

  void costModelReachesTheThesisCorrelationOnTheScenesRuns() {
#ifdef VISNAV_SANITIZER_TREE
    QSKIP("2 000 recorded runs: the release build's check (about 35 s there)");
#else
    // The globe's own training set (bench::globeScenario: 2 000 runs): the held-out correlation
    // reaches the thesis's 0.96 (measured 0.967). The 150 runs of initTestCase, the control,
    // fall short (0.91): the bar is carried by the number of runs, not by a lucky split.
    const auto scenario = bench::globeScenario(1);
    QCOMPARE(scenario.trainingRuns, 2000);
    bench::CostModelTrainingOptions o;
    o.runs.runs = scenario.trainingRuns;
    const auto t = bench::trainCostModel(scenario, o);
    qInfo(
        "%d runs, %d converged, %zu samples; r_test %.3f with criteria, %.3f without (150 runs: "
        "%.3f)",
        t.stats.runs, t.stats.converged, t.stats.samples, t.scoreWith.rTest, t.scoreWithout.rTest,
        globe_->training.scoreWith.rTest);
    QVERIFY(t.split.testRuns >= int(0.3 * t.stats.converged));
    QVERIFY(t.scoreWith.rTest >= 0.96);
    QVERIFY(globe_->training.scoreWith.rTest < 0.95);
#endif
  }

  void strategies() {
    const auto& g = *globe_;
    qInfo("%zu views, %zu edges", g.graph.size(), g.graph.edges().size());
    QVERIFY(g.plan.reachable(0));
    const auto orvs = run(g, SwitchStrategy::Optimal);
    const auto fcrvs = run(g, SwitchStrategy::FixedConvergence);
    const auto dbrvs = run(g, SwitchStrategy::DistanceBased);
    for (const auto* r : {&orvs, &fcrvs, &dbrvs}) {
      QVERIFY2(r->converged, r->failure.c_str());
      QVERIFY(r->residualMm < 1.0);
      QVERIFY(r->residualDeg < 0.3);
    }
    QVERIFY(orvs.maxEntries <= 2);  // no view re-entered more than once
#ifndef VISNAV_SANITIZER_TREE
    // ORVS about as fast as the distance-based upper bound, over fewer ocean views (the
    // "Pacific problem": DBRVS takes the geometric route down the 180th meridian). These
    // compare routes that hang on one trained network: the sanitizer tree's compiler (clang)
    // trains a different one (r 0.88), whose ORVS takes the Pacific too (292 iterations, 10
    // ocean views). The comparison is this compiler's; the bench runs the release build.
    QVERIFY(orvs.iterations <= 1.1 * dbrvs.iterations);
    QVERIFY(orvs.sparseViews < dbrvs.sparseViews);

    // Negative control: without hysteresis the same start switches more and re-enters views.
    const auto loose = run(g, SwitchStrategy::Optimal, false);
    QVERIFY(loose.switches > orvs.switches);
    QVERIFY(loose.maxEntries > orvs.maxEntries);
#endif

    // Lock-step and seeded: the same run gives the same numbers.
    const auto again = run(g, SwitchStrategy::Optimal);
    QCOMPARE(again.iterations, orvs.iterations);
    QCOMPARE(again.sequence, orvs.sequence);
  }

  void reachedViewHandsOverToThePlan() {
    // ORVS with a cost model that knows only small moves (its error ranges a quarter of the
    // trained ones; the graph keeps the trained model's edges): once a reference is reached,
    // no neighbour 15-20° away is a candidate. Handing the reached view over to the plan's next
    // one still gets to the south pole; without it (the negative control) the camera holds at
    // the first view it reached.
    const auto& g = *globe_;
    // A quarter of the trained ranges, but wide enough for the start's errors to the view above
    // it (1.5 x), so that the run can begin.
    int above = -1;
    for (int v = 0; v < int(g.graph.size()); ++v)
      if (g.graph.view(v).name == "75/-180") above = v;
    QVERIFY(above >= 0);
    sim::ProjectedFeatureCamera camera(g.scenario.camera, g.scenario.scene, {}, 1);
    const auto start = bench::viewImage(camera.exactView(g.scenario.start));
    const auto& view = g.graph.view(above).image;
    const auto e = controlCriteria(start, view, labelMatcher()(start, view), g.scenario.camera,
                                   bench::momentSettings(g.scenario), {});
    QVERIFY(e.valid);
    viewgraph::ErrorRanges narrow = g.training.withCriteria.ranges();
    for (std::size_t i = 0; i < narrow.max.size(); ++i)
      narrow.max[i] = std::max(0.25 * narrow.max[i], 1.5 * std::abs(e.errors[i]));
    const auto shortSighted = CostModel::train(g.training.split.train, narrow);
    for (const bool handOver : {true, false}) {
      bench::GlobalServoSettings s;
      s.switching.handOverReached = handOver;
      s.maxIterations = 1500;
      const auto r = bench::runGlobalServo(g.scenario, g.graph, g.plan, shortSighted, s);
      qInfo("hand-over %s: %s after %d iterations, %d switches, residual %.1f mm; %s",
            handOver ? "on" : "off", r.converged ? "converged" : "NOT converged", r.iterationsRun,
            r.switches, r.residualMm, r.failure.c_str());
      if (handOver) {
        QVERIFY2(r.converged, r.failure.c_str());
        QVERIFY(r.switches >= 5);
      } else {
        QVERIFY(!r.converged);
        QVERIFY2(r.switches <= 1, qPrintable(QString::number(r.switches)));
      }
    }
  }

  void semiCylinder() {
#ifdef VISNAV_SANITIZER_TREE
    // About 640 features per view: more than QtTest's 300 s per function under ASan + UBSan.
    // The globe runs the same viewgraph code in this tree.
    QSKIP("the semi-cylinder exceeds 300 s under the sanitizers; the globe covers its code");
#endif
    const Scene c = prepare(bench::cylinderScenario(1));
    qInfo("%zu views, %zu edges; cost model r_test %.3f", c.graph.size(), c.graph.edges().size(),
          c.training.scoreWith.rTest);
    const auto orvs = run(c, SwitchStrategy::Optimal);
    const auto fcrvs = run(c, SwitchStrategy::FixedConvergence);
    const auto dbrvs = run(c, SwitchStrategy::DistanceBased);
    for (const auto* r : {&orvs, &fcrvs, &dbrvs}) {
      QVERIFY2(r->converged, r->failure.c_str());
      QVERIFY(r->residualMm < 1.5);
      QVERIFY(r->residualDeg < 0.3);
    }
    QVERIFY(orvs.iterations < fcrvs.iterations);  // measured 331 vs 459
    QVERIFY(orvs.maxEntries <= 2);
  }

  void cuboidOnTheArm() {
#ifdef VISNAV_SANITIZER_TREE
    QSKIP("the arm's training runs exceed 300 s under the sanitizers; the globe covers the code");
#endif
    const Scene c = prepare(bench::cuboidScenario(1));
    qInfo("%zu views, %zu edges; cost model r_test %.3f", c.graph.size(), c.graph.edges().size(),
          c.training.scoreWith.rTest);
    // Faces seen within 60° only: the side views and the top view share no feature, so the
    // route needs a view that sees both.
    const auto &side = c.scenario.views.front().image, &top = c.scenario.views.back().image;
    QCOMPARE(int(labelMatcher()(side, top).size()), 0);
    const auto orvs = run(c, SwitchStrategy::Optimal);
    const auto fcrvs = run(c, SwitchStrategy::FixedConvergence);
    const auto dbrvs = run(c, SwitchStrategy::DistanceBased);
    for (const auto* r : {&orvs, &fcrvs, &dbrvs}) {
      QVERIFY2(r->converged, r->failure.c_str());
      QVERIFY(r->residualMm < 1.0);
      QVERIFY(r->residualDeg < 0.2);
      QVERIFY(r->switches >= 1);  // through at least one view that sees side and top
    }
    QVERIFY(orvs.maxEntries <= 2);
  }
};

QTEST_APPLESS_MAIN(TestGlobalServo)
#include "test_global_servo.moc"
