// A short seeded gain-tuning run (thesis sec. 5.3.1) on the projected-feature camera: the cost of
// eq. 5.24 over resources/scenarios/tune-6dof.json's four starts (shortened horizon, fewer
// features so it stays fast) must fall measurably below the hand-tuned defaults'; negative
// controls: the cost is deterministic (same gains, same cost) and detuned gains cost more.

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include "tune_problem.h"
#include "visnav_build_paths.h"

using namespace visnav;

class TestGainTuning : public QObject {
  Q_OBJECT

 private slots:
  void shortRunCutsTheCost() {
    auto s = bench::loadServoScenario(std::string(visnav::build_paths::sourceDir()) +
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
    QVERIFY(tuned < hand / 2.0);  // the issue's bar, already on this short run
    QVERIFY(h.size() >= 5 && h.back().best <= h.front().best);
  }

  void costBreakdownBoundsTheRatio() {
    // eq. 5.24 split up: the parts add to the cost; the first image of every start (no gain can
    // change it) and the noise floor (the same gains at the desired pose) bound the ratio
    auto s = bench::loadServoScenario(std::string(visnav::build_paths::sourceDir()) +
                                      "/resources/scenarios/tune-6dof.json");
    s.features = 60;
    s.tuning.horizon = 2.0;
    s.tuning.piecewiseLinear = false;   // the left-rectangle sum first: its bound is 1/(1 - 0.8^2)
    s.tuning.convergencePenalty = 0.0;  // pure eq. 5.24
    const bench::ServoTuningProblem p(s);
    const auto b = p.breakdown(s.gains, s.tuning.starts);
    double sum = 0;
    for (double c : b.perDof) sum += c;
    QCOMPARE(int(b.perDof.size()), 6);
    QCOMPARE(b.penalty, 0.0);
    QVERIFY(std::abs(sum - b.total) <= 1e-12 * b.total);
    QVERIFY(std::abs(b.total - p.cost(s.gains, s.tuning.starts)) <= 1e-12 * b.total);
    const std::vector<bench::ServoStart> atGoal(4, bench::ServoStart{});
    const auto floor = p.breakdown(s.gains, atGoal);
    qInfo(
        "hand-tuned: total %.3e, first images %.3e (bound %.2fx), piecewise-linear %.3e, "
        "noise floor %.3e",
        b.total, b.firstImage, b.total / b.firstImage, b.piecewiseLinear, floor.total);
    // a first-order loop at 5 /s with 40 ms images: sum e^2 = e0^2 / (1 - 0.8^2) = 2.78 e0^2
    QVERIFY(b.total / b.firstImage > 2.2 && b.total / b.firstImage < 3.2);
    QVERIFY(b.piecewiseLinear < b.total);
    QCOMPARE(b.leftRectangle, b.total);
    QVERIFY(floor.total < 0.1 * b.total);
    // the default, the continuous integral: the first iteration's irreducible part is e_0^2 dt / 3
    // (e_1 = 0), and the first-order loop pays dt e_0^2 (1 + 0.8 + 0.64) / 3 / (1 - 0.64) = 6.8 of
    // it
    auto sl = s;
    sl.tuning.piecewiseLinear = true;
    const bench::ServoTuningProblem pl(sl);
    const auto bl = pl.breakdown(s.gains, s.tuning.starts);
    qInfo("piecewise linear: total %.3e, first images %.3e (bound %.2fx)", bl.total, bl.firstImage,
          bl.total / bl.firstImage);
    QCOMPARE(bl.total, b.piecewiseLinear);
    QVERIFY(std::abs(bl.total - pl.cost(s.gains, s.tuning.starts)) <= 1e-12 * bl.total);
    QVERIFY(std::abs(bl.firstImage - b.firstImage / 3.0) <= 1e-12 * bl.firstImage);
    QVERIFY(bl.total / bl.firstImage > 5.0 && bl.total / bl.firstImage < 8.5);
    // the convergence penalty: with 60 features and 2 s some starts miss < 0.1 deg held for 10
    // iterations; each adds the fraction of the scenario gains' own cost, nothing else changes
    auto sp = sl;
    sp.tuning.convergencePenalty = 0.5;
    const bench::ServoTuningProblem pp(sp);
    const auto bp = pp.breakdown(s.gains, s.tuning.starts);
    qInfo("penalty: %d of 4 starts unconverged, penalty per start %.3e", bp.unconverged,
          pp.penaltyPerStart());
    QCOMPARE(pp.penaltyPerStart(), 0.5 * bl.total);
    QVERIFY(std::abs(bp.total - bl.total - bp.unconverged * pp.penaltyPerStart() / 4.0) <=
            1e-12 * bp.total);
    // negative control: a start displaced twice as far costs about four times as much
    auto twice = s.tuning.starts;
    for (auto& st : twice) {
      st.offset *= 2;
      st.rotationDeg *= 2;
    }
    const double c2 = p.cost(s.gains, twice);
    QVERIFY(c2 > 3.0 * b.total && c2 < 5.0 * b.total);
  }

  void depthMomentIsSelectable() {
    // f_zd (eq. 5.7) instead of the mean scale (eq. 5.6): the 4-DOF thesis case still converges;
    // a bad value is refused naming the field
    auto s = bench::loadServoScenario(std::string(visnav::build_paths::sourceDir()) +
                                      "/resources/scenarios/thesis-4dof.json");
    s.depthMoment = "mean_distance";
    s.episode.keepTrace = false;
    const auto run = bench::runServoScenario(s);
    qInfo("thesis-4dof with f_zd: converged %d at %d, residual %.3f mm %.3f deg",
          int(run.result.converged), run.result.iterations, run.result.residualMm,
          run.result.residualDeg);
    QVERIFY(run.result.converged);
    QVERIFY(run.result.residualMm < 0.5 && run.result.residualDeg < 0.5);
    QTemporaryDir dir;
    const QString file = dir.filePath("bad.json");
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"name": "bad", "start": {"offset": [0, 0, 0], "rotation_deg": [0, 0, 0]},
               "moments": {"dofs": 4, "depth": "scale"}})");
    f.close();
    bool named = false;
    try {
      bench::loadServoScenario(file.toStdString());
    } catch (const std::runtime_error& e) {
      named = std::string(e.what()).find("moments.depth") != std::string::npos;
      qInfo("%s", e.what());
    }
    QVERIFY(named);
  }
};

QTEST_GUILESS_MAIN(TestGainTuning)
#include "test_gain_tuning.moc"
