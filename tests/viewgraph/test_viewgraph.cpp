// core/viewgraph without a scene: eq. 6.1's normalisation, the network's inputs, Dijkstra to the
// goal, the cost model learning a known function, its storage and the errors on bad input.
#include <QtTest>
#include <cmath>
#include <limits>
#include <random>

#include "visnav/viewgraph/cost_model_evaluation.h"
#include "visnav/viewgraph/reference_view_graph.h"
#include "visnav/viewgraph/view_switcher.h"
#include "visnav/viewgraph/viewgraph_error.h"

using namespace visnav;
using namespace visnav::viewgraph;

namespace {

/// A view whose features carry labels [first, first + n).
ReferenceView labelledView(const std::string& name, int first, int n) {
  ReferenceView v;
  v.name = name;
  for (int i = 0; i < n; ++i) {
    vision::AugmentedFeature f;
    f.u = float(40 + (i * 37) % 560);
    f.v = float(40 + (i * 53) % 400);
    f.sigma = 3.f;
    v.image.features.features.push_back(f);
    v.image.labels.push_back(first + i);
  }
  return v;
}

ControlCriteria criteriaWithErrors(const servo::DofArray& e) {
  ControlCriteria c;
  c.valid = true;
  c.errors = e;
  return c;
}

}  // namespace

class TestViewGraph : public QObject {
  Q_OBJECT
 private slots:
  void summedErrorNormalisesEachErrorByItsRange() {
    ErrorRanges r;
    r.include({0.2, -0.1, 0.05, 0.3, 0.0, -0.4});
    r.include({-0.4, 0.05, 0.1, 0.1, 0.2, 0.2});
    QCOMPARE(r.max[0], 0.4);
    QCOMPARE(r.max[5], 0.4);
    auto c = criteriaWithErrors({0.2, -0.1, 0.2, 0.15, 0.1, -0.8});
    renormalise(c, r);
    QCOMPARE(c.normalisedErrors[0], 0.5);
    QCOMPARE(c.normalisedErrors[1], 1.0);
    QCOMPARE(c.normalisedErrors[2], 1.0);  // beyond its range: clamped
    QCOMPARE(c.normalisedErrors[5], 1.0);
    QVERIFY(std::abs(c.summedError - (0.5 + 1.0 + 1.0 + 0.5 + 0.5 + 1.0)) < 1e-12);  // eq. 6.1
    QCOMPARE(int(networkInputs(c, false).size()), kErrorInputs);
    QCOMPARE(int(networkInputs(c, true).size()), kErrorInputs + kCriteriaInputs);
    QCOMPARE(networkInputNames(true).size(), networkInputs(c, true).size());
  }

  void labelsMatchAndEdgesNeedFiveSharedFeatures() {
    ReferenceViewGraph g;
    g.addView(labelledView("a", 0, 20));
    g.addView(labelledView("b", 16, 20));  // shares 4 with a
    g.addView(labelledView("c", 30, 20));  // shares 6 with b
    const auto unit = [](const ReferenceView&, const ReferenceView&,
                         const std::vector<vision::FeatureMatch>&) { return 1.0; };
    g.connect(labelMatcher(), unit, 5);
    QCOMPARE(int(g.edges().size()), 1);
    QCOMPARE(g.edges()[0].a, 1);
    QCOMPARE(g.edges()[0].b, 2);
    QCOMPARE(g.edges()[0].shared, 6);
    // An infinite cost (not servoable, or beyond the model's training ranges) is no edge.
    const auto infinite = [](const ReferenceView&, const ReferenceView&,
                             const std::vector<vision::FeatureMatch>&) {
      return std::numeric_limits<double>::infinity();
    };
    ReferenceViewGraph h = g;
    h.connect(labelMatcher(), infinite, 5);
    QVERIFY(h.edges().empty());
    const auto none = labelMatcher()(ViewImage{}, g.view(0).image);
    QVERIFY(none.empty());
    QVERIFY_THROWS_EXCEPTION(ViewGraphError, g.view(3));
  }

  void dijkstraTakesTheCheapestWayNotTheShortest() {
    // 0 - 1 - 2 - 3 (goal) at cost 10 each way, and a shortcut 0 - 3 that costs 50 from 0.
    ReferenceViewGraph g;
    g.addView(labelledView("v0", 0, 30));
    g.addView(labelledView("v1", 10, 30));
    g.addView(labelledView("v2", 30, 30));
    ReferenceView v3 = labelledView("v3", 50, 30);
    const ReferenceView extra = labelledView("", 0, 8);  // v3 also sees 8 features of v0
    for (int k = 0; k < 8; ++k) {
      v3.image.features.features.push_back(extra.image.features.features[std::size_t(k)]);
      v3.image.labels.push_back(k);
    }
    g.addView(v3);
    // Shared labels: v0-v1 20, v1-v2 10, v2-v3 10, v0-v3 8 (the shortcut), v1-v3 0.
    g.addView(labelledView("far", 1000, 10));
    const auto cost = [](const ReferenceView& a, const ReferenceView& b,
                         const std::vector<vision::FeatureMatch>&) {
      return (a.name == "v0" && b.name == "v3") ? 50.0 : 10.0;
    };
    g.connect(labelMatcher(), cost, 5);
    const GoalPlan p = planToGoal(g, 3);
    QCOMPARE(p.costToGoal[0], 30.0);
    QCOMPARE(p.hops[0], 3);
    QCOMPARE(p.pathFrom(0), (std::vector<int>{0, 1, 2, 3}));
    QCOMPARE(p.hops[3], 0);
    QVERIFY(!p.reachable(4));
    QVERIFY(std::isinf(p.costToGoal[4]));
    QVERIFY(p.pathFrom(4).empty());
    QVERIFY_THROWS_EXCEPTION(ViewGraphError, planToGoal(g, 7));
    // A negative cost is refused, naming both views.
    const auto negative = [](const ReferenceView&, const ReferenceView&,
                             const std::vector<vision::FeatureMatch>&) { return -1.0; };
    try {
      g.connect(labelMatcher(), negative, 5);
      QFAIL("a negative edge cost was accepted");
    } catch (const ViewGraphError& e) {
      QVERIFY(std::string(e.what()).find("'v0'") != std::string::npos);
    }
  }

  void costModelLearnsAKnownCostAndCriteriaMatter() {
    // Iterations to go = 100 x (summed error) x (1.5 - C_n): the criteria carry half the signal,
    // so the model without them must correlate clearly worse (the negative control).
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<CostSample> samples;
    for (int run = 0; run < 60; ++run)
      for (int k = 0; k < 20; ++k) {
        ControlCriteria c = criteriaWithErrors({u(rng), u(rng), u(rng), u(rng), u(rng), u(rng)});
        c.pair.correspondences = std::size_t(5 + 35 * u(rng));
        c.pair.normalisedCorrespondences = double(c.pair.correspondences) / 40.0;
        double sum = 0;
        for (double e : c.errors) sum += e;
        samples.push_back({c, 100.0 * sum / 6.0 * (1.5 - c.pair.normalisedCorrespondences), run});
      }
    const auto split = splitByRun(samples, 0.3, 1);
    QCOMPARE(split.testRuns, 18);
    QCOMPARE(split.trainRuns, 42);
    const ErrorRanges ranges = rangesOf(split.train);
    const auto with = CostModel::train(split.train, ranges, {});
    CostModelSettings fOnly;
    fOnly.withCriteria = false;
    const auto without = CostModel::train(split.train, ranges, fOnly);
    const auto sWith = scoreCostModel(with, split), sWithout = scoreCostModel(without, split);
    qInfo("r_test with criteria %.3f, without %.3f; rmse_test %.4f / %.4f", sWith.rTest,
          sWithout.rTest, sWith.rmseTest, sWithout.rmseTest);
    QVERIFY(sWith.rTest > 0.95);
    QVERIFY(sWith.rTest - sWithout.rTest > 0.1);
    QVERIFY(sWith.rmseTest < sWithout.rmseTest);
    // Table 6.1: C_n correlates negatively, the summed error positively.
    const auto table = criterionCorrelations(samples, ranges);
    const auto r = [&](const std::string& n) {
      for (const auto& x : table)
        if (x.name == n) return x.r;
      return 99.0;
    };
    QVERIFY(r("C_n") < -0.2);
    QVERIFY(r("f_hat") > 0.5);

    // Stored and read back: the same predictions.
    const CostModel back = CostModel::deserialize(with.serialize());
    QCOMPARE(back.withCriteria(), true);
    // Beyond the training ranges a pair is an extrapolation.
    auto far = criteriaWithErrors({2 * ranges.max[0], 0, 0, 0, 0, 0});
    QVERIFY(!withinRanges(far, ranges));
    QVERIFY(withinRanges(split.train[0].criteria, ranges));
    for (int k = 0; k < 20; ++k)
      QVERIFY(std::abs(back.predict(split.test[std::size_t(k)].criteria) -
                       with.predict(split.test[std::size_t(k)].criteria)) < 1e-6);
    const CostModel copy = with;
    QVERIFY(std::abs(copy.predict(samples[0].criteria) - with.predict(samples[0].criteria)) < 1e-6);
  }

  void badModelsAndSamplesAreRefusedByName() {
    const auto refuses = [](const std::string& text, const std::string& field) {
      try {
        CostModel::deserialize(text);
      } catch (const ViewGraphError& e) {
        return std::string(e.what()).find(field) != std::string::npos;
      }
      return false;
    };
    QVERIFY(refuses("not a model", "visnav_cost_model"));
    QVERIFY(refuses("%YAML:1.0\nvisnav_cost_model: 1\nscale: 0\n", "scale"));
    QVERIFY(refuses("%YAML:1.0\nvisnav_cost_model: 1\nscale: 10\nerror_ranges: [1, 2]\n",
                    "error_ranges"));
    QVERIFY(
        refuses("%YAML:1.0\nvisnav_cost_model: 1\nscale: 10\nerror_ranges: [1, 1, 1, 1, 1, 1]\n",
                "network"));
    QVERIFY_THROWS_EXCEPTION(ViewGraphError, CostModel().predict(ControlCriteria{}));
    std::vector<CostSample> one{{criteriaWithErrors({0, 0, 0, 0, 0, 0}), 1.0, 0}};
    QVERIFY_THROWS_EXCEPTION(ViewGraphError, CostModel::train(one, {}, {}));
    std::vector<CostSample> invalid{{ControlCriteria{}, 1.0, 0}, {ControlCriteria{}, 2.0, 1}};
    QVERIFY_THROWS_EXCEPTION(ViewGraphError, CostModel::train(invalid, {}, {}));
    QVERIFY_THROWS_EXCEPTION(ViewGraphError, parseSwitchStrategy("fastest"));
    QVERIFY(parseSwitchStrategy("ORVS") == SwitchStrategy::Optimal);
  }

  void switcherHoldsStillWhenNothingMatchesAndPicksTheViewNearestTheGoal() {
    // Three overlapping views in a row along x (10 shared labels between neighbours), the goal
    // at the far end; DBRVS needs no cost model.
    ReferenceViewGraph g;
    for (int k = 0; k < 3; ++k) {
      ReferenceView v = labelledView("v" + std::to_string(k), 20 * k, 30);
      v.pose = Eigen::Isometry3d(Eigen::Translation3d(0.1 * k, 0, 0));
      g.addView(v);
    }
    g.connect(labelMatcher(), [](const ReferenceView&, const ReferenceView&,
                                 const std::vector<vision::FeatureMatch>&) { return 1.0; });
    QCOMPARE(int(g.edges().size()), 2);
    const CostModel untrained;
    SwitchingSettings s;
    s.strategy = SwitchStrategy::DistanceBased;
    ViewSwitcher sw(g, planToGoal(g, 2), untrained,
                    geometry::CameraIntrinsics::centred(640, 480, 600),
                    servo::GenericMomentsSettings{}, labelMatcher(), s);
    // The current image shows view 0 whole and 10 features of view 1: DBRVS takes view 1, the
    // matchable one nearest the goal.
    const ViewImage both = labelledView("", 0, 30).image;
    QCOMPARE(sw.update(both), 1);
    // Nothing matches: no reference (hold still), and again on the next cycle.
    const ViewImage none = labelledView("", 5000, 30).image;
    QCOMPARE(sw.update(none), -1);
    QCOMPARE(sw.update(none), -1);
    QCOMPARE(sw.update(both), 1);
    // ORVS without a trained model is refused, naming the strategy.
    s.strategy = SwitchStrategy::Optimal;
    QVERIFY_THROWS_EXCEPTION(ViewGraphError,
                             ViewSwitcher(g, planToGoal(g, 2), untrained,
                                          geometry::CameraIntrinsics::centred(640, 480, 600),
                                          servo::GenericMomentsSettings{}, labelMatcher(), s));
  }

  void pearsonOfKnownSeries() {
    QCOMPARE(pearson({1, 2, 3}, {2, 4, 6}), 1.0);
    QCOMPARE(pearson({1, 2, 3}, {3, 2, 1}), -1.0);
    QCOMPARE(pearson({1, 1, 1}, {1, 2, 3}), 0.0);
    QCOMPARE(pearson({1, 2}, {1, 2, 3}), 0.0);
  }
};

QTEST_APPLESS_MAIN(TestViewGraph)
#include "test_viewgraph.moc"
