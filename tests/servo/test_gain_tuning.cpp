// A short seeded gain-tuning run (thesis sec. 5.3.1) on the projected-feature camera: the cost of
// eq. 5.24 over resources/scenarios/tune-6dof.json's four starts (shortened horizon, fewer
// features so it stays fast) must fall measurably below the hand-tuned defaults'; negative
// controls: the cost is deterministic (same gains, same cost) and detuned gains cost more.

#include <QtTest>

#include "tune_problem.h"

using namespace visnav;

class TestGainTuning : public QObject {
  Q_OBJECT

 private slots:
  void shortRunCutsTheCost() {
    auto s = bench::loadServoScenario(std::string(VISNAV_SOURCE_DIR) +
                                      "/resources/scenarios/tune-6dof.json");
    s.features = 60;
    s.tuning.horizon = 2.0;
    const bench::ServoTuningProblem p(s);
    QCOMPARE(p.dimension(), 12);
    const double hand = p.cost(s.gains, s.tuning.starts);
    QCOMPARE(p.cost(s.gains, s.tuning.starts), hand);  // deterministic
    servo::MomentGains slow = s.gains;
    for (auto& k : slow.kp) k *= 0.3;
    const double detuned = p.cost(slow, s.tuning.starts);
    tuning::CmaEsSettings cs;
    cs.seed = 3;
    cs.preselection = true;
    tuning::CmaEs es(p.encode(s.gains), cs);
    std::vector<bench::TuningGeneration> h;
    bench::runTuning(p, es, 66, h);
    const auto best = p.decode(es.best());
    const double tuned = p.cost(best, s.tuning.starts);
    qInfo(
        "eq. 5.24 over 4 starts: hand-tuned %.3e, detuned (kp x 0.3) %.3e, after %ld "
        "evaluations %.3e (%.2fx)",
        hand, detuned, es.evaluations(), tuned, hand / tuned);
    QVERIFY(detuned > 1.5 * hand);
    QCOMPARE(tuned, es.bestCost());
    QVERIFY(tuned < hand / 1.15);
    QVERIFY(h.size() >= 5 && h.back().best <= h.front().best);
  }
};

QTEST_GUILESS_MAIN(TestGainTuning)
#include "test_gain_tuning.moc"
