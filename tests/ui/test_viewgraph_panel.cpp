// The global-servoing panel offscreen (issue 8, item 8): on the globe, train a small cost model
// through the panel (the progress bar, table 6.1's fifteen criteria, table 6.2), run ORVS to
// convergence through it and compare with a direct bench::runGlobalServo on the same model
// (seeded and lock-step: the same iterations, switches and route), the timeline's one marker
// per switch, the view graph's planned path and tooltips, and Stop ending a real-time run
// within a second; trainAndRun (visnav --viewgraph) with the scene loaded already or not.

#include <QElapsedTimer>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTableWidget>
#include <QtTest>
#include <cmath>

#include "view_graph_view.h"
#include "viewgraph_panel.h"
#include "viewgraph_timeline.h"

using namespace visnav;

class TestViewGraphPanel : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  std::unique_ptr<QSettings> settings_;
  std::unique_ptr<ui::ViewGraphPanel> panel_;

 private slots:
  void initTestCase() {
    settings_ = std::make_unique<QSettings>(tmp_.filePath("viewgraph.ini"), QSettings::IniFormat);
    panel_ = std::make_unique<ui::ViewGraphPanel>(*settings_);
    panel_->resize(1400, 900);
    connect(panel_.get(), &ui::ViewGraphPanel::errorShown, this,
            [](const QString& what) { qWarning("panel: %s", qPrintable(what)); });
    QSignalSpy loaded(panel_.get(), &ui::ViewGraphPanel::sceneLoaded);
    panel_->setScene("globe");
    panel_->show();  // the scene was asked for already: showing does not load it again
    QVERIFY(loaded.wait(30000));
    QCOMPARE(loaded.count(), 1);
    QCOMPARE(int(panel_->scene()->views.size()), 199);
    QCOMPARE(panel_->trainingRuns(), panel_->scene()->trainingRuns);  // the scene's default
    QVERIFY(!panel_->runButton()->isEnabled());                       // nothing trained yet
  }

  void trainsThroughThePanel() {
    auto& p = *panel_;
    p.setTrainingRuns(30);
    QSignalSpy done(&p, &ui::ViewGraphPanel::trainingFinished);
    QSignalSpy progress(p.session(), &ui::ViewGraphSession::trainingProgress);
    QVERIFY(p.trainButton()->isEnabled());
    p.trainButton()->click();
    QVERIFY(!p.trainButton()->isEnabled());
    QVERIFY(p.stopButton()->isEnabled());
    QVERIFY(done.wait(45000));
    QVERIFY(progress.count() >= 30);  // one per recorded run, and the end
    QCOMPARE(p.progressBar()->value(), 30);
    QCOMPARE(p.progressBar()->maximum(), 30);
    QVERIFY(p.model());
    QCOMPARE(p.model()->training.stats.runs, 30);

    auto* corr = p.correlationTable();
    QCOMPARE(corr->rowCount(), 15);
    for (int r = 0; r < corr->rowCount(); ++r) {
      QVERIFY(!corr->verticalHeaderItem(r)->text().isEmpty());
      const double v = corr->item(r, 0)->data(Qt::UserRole).toDouble();
      QVERIFY2(std::isfinite(v) && std::abs(v) <= 1.0,
               qPrintable(corr->verticalHeaderItem(r)->text()));
      QCOMPARE(v, p.model()->training.correlations[std::size_t(r)].r);
    }
    auto* scores = p.scoreTable();
    QCOMPARE(scores->item(0, 0)->data(Qt::UserRole).toDouble(),
             p.model()->training.scoreWith.rTest);
    QCOMPARE(scores->item(1, 2)->data(Qt::UserRole).toDouble(),
             p.model()->training.scoreWithout.rmseTest);
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 3; ++c)
        QVERIFY(std::isfinite(scores->item(r, c)->data(Qt::UserRole).toDouble()));
    QVERIFY(p.runButton()->isEnabled());
    // the goal's tooltip names it with its cost (0) and hops (0)
    const auto tip = p.graphView()->viewToolTip(p.scene()->goal);
    QVERIFY2(tip.contains("south pole") && tip.contains("cost to goal 0") && tip.contains("0 hops"),
             qPrintable(tip));
  }

  void orvsRunMatchesTheBench() {
    auto& p = *panel_;
    QVERIFY(p.model());
    p.setStrategy(viewgraph::SwitchStrategy::Optimal);
    p.setPaced(false);
    QVERIFY(p.runButton()->isEnabled());
    QSignalSpy finished(&p, &ui::ViewGraphPanel::runFinished);
    QSignalSpy updates(&p, &ui::ViewGraphPanel::runUpdated);
    p.runButton()->click();
    QVERIFY(finished.wait(30000));
    QVERIFY(updates.count() >= 1);
    QVERIFY(p.result());
    const auto& shown = *p.result();

    const auto& m = *p.model();
    bench::GlobalServoSettings s;
    s.switching.strategy = viewgraph::SwitchStrategy::Optimal;
    const auto direct =
        bench::runGlobalServo(*m.scenario, m.graph, m.plan, m.training.withCriteria, s);
    qInfo("panel: %d iterations, %d switches; direct: %d iterations, %d switches (%s)",
          shown.iterations, shown.switches, direct.iterations, direct.switches,
          direct.failure.c_str());
    QVERIFY2(direct.converged, direct.failure.c_str());
    QVERIFY(shown.converged);
    QCOMPARE(shown.iterations, direct.iterations);
    QCOMPARE(shown.iterationsRun, direct.iterationsRun);
    QCOMPARE(shown.switches, direct.switches);
    QCOMPARE(shown.sequence, direct.sequence);
    QVERIFY(direct.switches >= 1);  // the route passes intermediate views
    QCOMPARE(p.shownIteration(), direct.iterations);
    QCOMPARE(p.shownSwitches(), direct.switches);
    QVERIFY(p.resultText().contains(QStringLiteral("after %1 iterations").arg(direct.iterations)));

    // one marker per switch, at the iterations the references changed
    auto* t = p.timeline();
    QCOMPARE(t->markerCount(), direct.switches);
    for (int i = 1; i < t->markerCount(); ++i)
      QVERIFY(t->markerIteration(i) > t->markerIteration(i - 1));
    QVERIFY(t->pointCount() >= direct.iterations);

    // the map: the reference is the goal, the planned path from it is the goal alone
    QCOMPARE(p.graphView()->reference(), m.plan.goal);
    QCOMPARE(p.graphView()->plannedPath(), std::vector<int>{m.plan.goal});
    const QPointF goal = p.graphView()->viewPosition(m.plan.goal);
    QCOMPARE(p.graphView()->viewAt(goal), m.plan.goal);
    QVERIFY(p.graphView()->rect().contains(goal.toPoint()));
  }

  void stopEndsARealTimeRun() {
    auto& p = *panel_;
    p.setPaced(true);  // 40 ms per iteration: the whole run would take about 15 s
    QVERIFY(p.runButton()->isEnabled());
    QSignalSpy finished(&p, &ui::ViewGraphPanel::runFinished);
    QSignalSpy updates(&p, &ui::ViewGraphPanel::runUpdated);
    p.runButton()->click();
    QVERIFY(updates.wait(10000));
    QTRY_VERIFY_WITH_TIMEOUT(p.shownIteration() >= 10, 10000);
    QVERIFY(finished.isEmpty());
    QElapsedTimer stopping;
    stopping.start();
    p.stopButton()->click();
    QVERIFY(finished.wait(1000));
    qInfo("stopped after %lld ms at iteration %d", stopping.elapsed(), p.result()->iterationsRun);
    QVERIFY(stopping.elapsed() < 1000);
    QVERIFY(!p.result()->converged);
    QCOMPARE(QString::fromStdString(p.result()->failure), QStringLiteral("stopped"));
    QVERIFY(p.result()->iterationsRun < 100);
    QTRY_VERIFY(p.runButton()->isEnabled());
    QVERIFY(!p.stopButton()->isEnabled());
  }

  // visnav --viewgraph NAME: train then run, whether the window has loaded the scene already
  // (it does when the panel is first shown) or the scene is still to load. A loaded scene does
  // not announce itself again, so waiting for sceneLoaded alone would wait forever (the bug
  // of app/gui/main.cpp before 131b31f).
  void trainAndRunWhetherTheSceneIsLoadedOrNot() {
    const auto trainsAndRuns = [](ui::ViewGraphPanel& p, int expectLoads) {
      QSignalSpy loaded(&p, &ui::ViewGraphPanel::sceneLoaded);
      QSignalSpy trained(&p, &ui::ViewGraphPanel::trainingFinished);
      QSignalSpy finished(&p, &ui::ViewGraphPanel::runFinished);
      p.setPaced(false);
      p.trainAndRun("globe");
      QVERIFY(finished.wait(90000));
      QCOMPARE(loaded.count(), expectLoads);
      QCOMPARE(trained.count(), 1);
      QVERIFY(p.model() && p.model()->training.stats.runs == 30);  // the runs kept for the globe
      QVERIFY(p.result() && p.result()->converged);
      QVERIFY(p.result()->switches >= 1);
    };
    QVERIFY(panel_->scene());  // loaded by initTestCase
    trainsAndRuns(*panel_, 0);
    ui::ViewGraphPanel fresh(*settings_);  // never shown: nothing loaded yet
    QVERIFY(!fresh.scene());
    trainsAndRuns(fresh, 1);
    QCOMPARE(fresh.result()->iterations, panel_->result()->iterations);  // seeded, lock-step
  }

  void settingsPersist() {
    panel_->setStrategy(viewgraph::SwitchStrategy::DistanceBased);
    panel_.reset();
    ui::ViewGraphPanel again(*settings_);
    QCOMPARE(again.sceneName(), QStringLiteral("globe"));
    QVERIFY(again.strategy() == viewgraph::SwitchStrategy::DistanceBased);
    QSignalSpy loaded(&again, &ui::ViewGraphPanel::sceneLoaded);
    again.show();  // loads the scene when first shown
    QVERIFY(loaded.wait(30000));
    QCOMPARE(again.trainingRuns(), 30);  // the runs chosen for this scene
  }
};

QTEST_MAIN(TestViewGraphPanel)
#include "test_viewgraph_panel.moc"
