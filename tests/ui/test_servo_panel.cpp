// The visual-servoing panel offscreen (issue 5, capabilities 7 and 4): a moments run of the
// 4-DOF thesis scenario to convergence on the projected-feature camera (the same numbers as
// `visnav-cli servo`, the plots get one point per iteration, zero gains do not converge), Stop
// in the middle of a paced run, and teaching an object reference view on the rendered poster:
// the set, its views and features in a temporary map database, the selection's stage counts,
// then a servo run to it from the displaced start.

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTableWidget>
#include <QtTest>
#include <cmath>

#include "osg_render_service.h"
#include "servo_bench_scenario.h"
#include "servo_error_chart.h"
#include "servo_match_view.h"
#include "servo_panel.h"
#include "servo_reference_store.h"
#include "visnav/store/database.h"
#include "visnav/store/view_repository.h"
#include "visnav_build_paths.h"

using namespace visnav;

namespace {

const QString k4Dof = QString::fromStdString(
    visnav::build_paths::sourcePath("/resources/scenarios/thesis-4dof.json"));

ui::RendererFactory osgFactory() {
  return [](const sim::World& w) {
    return std::shared_ptr<sim::RenderBackend>(simosg::createOsgRenderService(w));
  };
}

/// Last value of every series of a chart.
std::vector<double> lastValues(const ui::ServoErrorChart& chart) {
  std::vector<double> out;
  for (int i = 0; i < chart.seriesCount(); ++i) out.push_back(chart.value(i, -1));
  return out;
}

/// First value of every series.
std::vector<double> firstValues(const ui::ServoErrorChart& chart) {
  std::vector<double> out;
  for (int i = 0; i < chart.seriesCount(); ++i) out.push_back(chart.value(i, 0));
  return out;
}

double maxAbs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

int scalarInt(store::Database& db, const char* sql) {
  auto st = db.prepare(sql);
  st.step();
  return int(st.columnInt64(0));
}

}  // namespace

class TestServoPanel : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;

  std::unique_ptr<QSettings> settings() {
    return std::make_unique<QSettings>(tmp_.filePath("servo.ini"), QSettings::IniFormat);
  }
  static bool load(ui::ServoPanel& panel, const QString& file) {
    QSignalSpy ready(&panel, &ui::ServoPanel::setupApplied);
    if (!panel.loadScenarioFile(file)) return false;
    return ready.wait(30000);
  }

 private slots:
  void momentsFourDofConvergesLikeTheCli() {
    auto s = settings();
    ui::ServoPanel panel(*s);
    panel.resize(1400, 900);
    panel.show();
    panel.setEnvironment({}, nullptr);  // projected-feature camera
    QVERIFY(load(panel, k4Dof));
    QVERIFY(panel.sourceText().contains("projected-feature"));
    panel.pacedBox()->setChecked(false);
    QSignalSpy done(&panel, &ui::ServoPanel::runFinished);
    panel.start();
    QVERIFY(done.wait(60000));
    const auto& r = panel.summary();
    qInfo("panel: converged %d at %d, %d run, residual %.4f mm %.4f deg, controller at %d",
          r.converged, r.iterations, r.iterationsRun, r.residualMm, r.residualDeg,
          r.controllerIterations);
    // issue 5, 4 DOF thesis case: residual < 0.5 mm and < 0.5 deg
    QVERIFY(r.converged);
    QVERIFY(r.controllerConverged);
    QVERIFY(r.residualMm < 0.5);
    QVERIFY(r.residualDeg < 0.5);
    // the same run as `visnav-cli servo` (same scene, seed, noise stream)
    const auto cli = bench::runServoScenario(bench::loadServoScenario(k4Dof.toStdString()));
    QCOMPARE(r.iterations, cli.result.iterations);
    QCOMPARE(r.iterationsRun, cli.result.iterationsRun);
    QCOMPARE(r.residualMm, cli.result.residualMm);
    // one point per iteration in all twelve series
    QCOMPARE(panel.featureChart()->seriesCount(), 6);
    QCOMPARE(panel.taskChart()->seriesCount(), 6);
    for (int i = 0; i < 6; ++i) {
      QCOMPARE(panel.featureChart()->pointCount(i), r.iterationsRun);
      QCOMPARE(panel.taskChart()->pointCount(i), r.iterationsRun);
    }
    // feature errors fell below 1 % of their initial largest value; task error near zero
    const double e0 = maxAbs(firstValues(*panel.featureChart()));
    const double e1 = maxAbs(lastValues(*panel.featureChart()));
    qInfo("feature errors: initial max %.4f, final max %.6f", e0, e1);
    QVERIFY(e0 > 0.01);
    QVERIFY(e1 < 0.01 * e0);
    QVERIFY(maxAbs(firstValues(*panel.taskChart())) > 20.0);  // 25 deg, 40 mm at the start
    QVERIFY(maxAbs(lastValues(*panel.taskChart())) < 0.5);
    QVERIFY(panel.resultText().contains("converged at iteration"));
    QVERIFY(panel.matchView()->matchCount() > 50);

    // Start after the end: a new run from the converged pose, on fresh plots
    QSignalSpy again(&panel, &ui::ServoPanel::runFinished);
    panel.start();
    QVERIFY(again.wait(60000));
    QVERIFY(panel.summary().converged);
    QCOMPARE(panel.summary().iterations, 0);  // already there
    QCOMPARE(panel.featureChart()->pointCount(0), panel.summary().iterationsRun);
    QCOMPARE(panel.taskChart()->pointCount(5), panel.summary().iterationsRun);

    // negative control: from the start again, zero proportional gains (edited in the table)
    // never converge
    QSignalSpy back(&panel, &ui::ServoPanel::setupApplied);
    panel.displacedStart();
    QVERIFY(back.wait(10000));
    auto* table = panel.findChild<QTableWidget*>("servoGainTable");
    QVERIFY(table);
    for (int row = 0; row < 6; ++row) table->item(row, 0)->setText("0");
    QSignalSpy done2(&panel, &ui::ServoPanel::runFinished);
    panel.start();
    QVERIFY(done2.wait(60000));
    QVERIFY(!panel.summary().converged);
    QVERIFY(panel.summary().residualMm > 40.0);  // still where it started (44.7 mm)
    QCOMPARE(panel.summary().iterationsRun, 750);
    QVERIFY(panel.resultText().contains("not converged"));
  }

  void stopWorksMidRun() {
    auto s = settings();
    ui::ServoPanel panel(*s);
    panel.setEnvironment({}, nullptr);
    QVERIFY(load(panel, k4Dof));
    panel.pacedBox()->setChecked(true);  // 40 ms per iteration
    QSignalSpy frames(&panel, &ui::ServoPanel::frameShown);
    panel.start();
    QTRY_VERIFY_WITH_TIMEOUT(frames.count() >= 10, 10000);
    QVERIFY(panel.stopButton()->isEnabled());
    panel.stop();
    QTRY_VERIFY_WITH_TIMEOUT(!panel.session()->running(), 5000);
    QTest::qWait(100);  // frames already queued arrive
    const int atStop = panel.featureChart()->pointCount(0);
    QTest::qWait(400);  // ten more ticks' time: nothing may arrive
    QCOMPARE(panel.featureChart()->pointCount(0), atStop);
    QVERIFY(atStop < 100);
    QVERIFY(!panel.summary().finished);
    QVERIFY(!panel.summary().converged);
    // negative control of the stop: Step runs exactly one more iteration
    QSignalSpy one(&panel, &ui::ServoPanel::frameShown);
    panel.step();
    QVERIFY(one.wait(5000));
    QTest::qWait(200);
    QCOMPARE(panel.featureChart()->pointCount(0), atStop + 1);
    QCOMPARE(one.count(), 1);
  }

  void storeRefusesBadCaptures() {
    auto db = store::Database::open(tmp_.filePath("refuse.db").toStdString());
    ui::ReferenceCapture c;
    c.images.push_back(cv::Mat(48, 64, CV_8UC3, cv::Scalar(90, 120, 150)));
    c.features.emplace_back();
    c.orbitDeg.emplace_back(0, 0);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ui::storeObjectReference(db, "", c));
    c.images.push_back(cv::Mat());  // an image that cannot be encoded, after a good one
    c.features.emplace_back();
    c.orbitDeg.emplace_back(10, 0);
    QVERIFY_THROWS_EXCEPTION(std::exception, ui::storeObjectReference(db, "broken", c));
    // all or nothing: no set, no view was left behind
    QCOMPARE(scalarInt(db, "SELECT COUNT(*) FROM object_sets"), 0);
    QCOMPARE(scalarInt(db, "SELECT COUNT(*) FROM views"), 0);
    c.images.pop_back();
    c.features.pop_back();
    c.orbitDeg.pop_back();
    const auto id = ui::storeObjectReference(db, "ok", c);
    QVERIFY(id > 0);
    QCOMPARE(scalarInt(db, "SELECT COUNT(*) FROM views"), 1);
  }

  void teachObjectReferenceAndServoToIt() {
    auto s = settings();
    auto db = store::Database::open(tmp_.filePath("teach.db").toStdString());
    ui::ServoPanel panel(*s);
    panel.resize(1400, 900);
    panel.show();
    panel.setEnvironment(osgFactory(), &db);
    QVERIFY(load(panel, k4Dof));
    QVERIFY2(panel.setup()->source == ui::ServoImageSource::Rendered,
             qPrintable(panel.sourceText()));
    QVERIFY(panel.sourceText().contains("rendered"));
    // jog away from the scenario's start to a new reference pose: z +10 mm, x -10 mm, Rz +2 deg
    QSignalSpy previews(panel.session(), &ui::ServoSession::updated);
    panel.jog(2, +1);
    panel.jog(0, -1);
    panel.jog(5, +1);
    QTRY_VERIFY_WITH_TIMEOUT(previews.count() >= 3, 20000);
    panel.setReferenceName("astronaut poster");
    QSignalSpy stored(&panel, &ui::ServoPanel::referenceStored);
    QSignalSpy applied(&panel, &ui::ServoPanel::setupApplied);
    panel.capture();
    QVERIFY(stored.wait(60000));
    QVERIFY(applied.count() > 0 || applied.wait(30000));
    const qint64 id = stored.first().first().toLongLong();
    QCOMPARE(panel.storedObjectSet(), id);

    // rows: one object set named as asked, five views (reference + 4 auxiliary) with features
    store::ViewRepository views(db);
    const auto sets = views.objectSets(0);
    QCOMPARE(int(sets.size()), 1);
    QCOMPARE(QString::fromStdString(sets.front().name), QStringLiteral("astronaut poster"));
    const auto v = views.viewsOfObjectSet(id, store::WithImages::Yes);
    QCOMPARE(int(v.size()), 5);
    QCOMPARE(scalarInt(db, "SELECT COUNT(*) FROM features"), 5);
    QCOMPARE(v.front().pan, 0.0);
    QCOMPARE(v.front().tilt, 0.0);
    for (const auto& view : v) {
      QVERIFY(view.features && view.features->count > 100);
      QCOMPARE(view.imageFormat, store::ImageFormat::Png);
      QCOMPARE(view.intrinsics.width, 640);
      QVERIFY(view.image.size() > 1000);
    }
    QVERIFY(std::abs(std::abs(v[1].pan) - 10.0 * M_PI / 180.0) < 1e-9);
    // the selection's stage counts, reported and consistent
    const auto c = panel.lastCounts();
    qInfo("selection: %d candidates, stage 1 %d, stage 2 %d, %d auxiliary views", c.candidates,
          c.afterSimilarity, c.afterMultiView, c.auxiliaryViews);
    QCOMPARE(c.auxiliaryViews, 4);
    QCOMPARE(c.candidates, v.front().features->count);
    QVERIFY(c.afterSimilarity <= c.candidates && c.afterSimilarity > 0);
    QVERIFY(c.afterMultiView <= c.afterSimilarity && c.afterMultiView >= 20);
    // the reference servoed to is what the database holds, after selection
    QCOMPARE(int(panel.setup()->reference.features.size()), c.afterMultiView);

    // servo to it from the scenario's displaced start (x 20 mm, z -40 mm, gamma 25 deg)
    QSignalSpy moved(&panel, &ui::ServoPanel::setupApplied);
    panel.displacedStart();
    QVERIFY(moved.wait(20000));
    panel.pacedBox()->setChecked(false);
    QSignalSpy frames(&panel, &ui::ServoPanel::frameShown);
    QElapsedTimer clock;
    clock.start();
    panel.start();
    // 40 iterations = 1.6 s: z (kp 1.0) decays to ~0.96^40 = 20 %, x and gamma far below
    QTRY_VERIFY_WITH_TIMEOUT(frames.count() >= 40 || panel.summary().finished, 90000);
    panel.stop();
    qInfo("rendered iterations: %.0f ms each; %s", double(clock.elapsed()) / frames.count(),
          qPrintable(panel.findChild<QLabel*>("servoResultLabel")->text()));
    QTRY_VERIFY_WITH_TIMEOUT(!panel.session()->running(), 5000);
    const auto first = firstValues(*panel.taskChart());
    const auto last = lastValues(*panel.taskChart());
    qInfo(
        "rendered servo to the taught view: %d iterations, task error start |x| %.1f mm "
        "|z| %.1f mm |gamma| %.2f deg, now %.2f mm %.2f mm %.3f deg",
        panel.summary().iterationsRun, first[0], first[2], first[5], last[0], last[2], last[5]);
    QVERIFY(std::abs(first[5]) > 20.0);
    QVERIFY(std::abs(last[0]) < 0.1 * std::abs(first[0]));
    QVERIFY(std::abs(last[2]) < 0.3 * std::abs(first[2]));
    QVERIFY(std::abs(last[5]) < 0.05 * std::abs(first[5]));
    QVERIFY(std::abs(last[1]) < 2.0);  // y is not excited
  }
};

QTEST_MAIN(TestServoPanel)
#include "test_servo_panel.moc"
