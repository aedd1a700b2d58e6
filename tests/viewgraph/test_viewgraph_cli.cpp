// `visnav-cli viewgraph train` end to end: the tables' numbers in its JSON, the stored model
// read back by core/viewgraph, the view graph stored with the map and read back (global servoing
// on it gives the numbers of the graph it came from), and bad options refused with nothing
// written.

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "../support/cli_run.h"
#include "global_servo_episode.h"
#include "view_graph_storage.h"
#include "visnav/store/statement.h"
#include "visnav/viewgraph/cost_model.h"

namespace {

using visnav::testing::runCli;

}  // namespace

class TestViewGraphCli : public QObject {
  Q_OBJECT
 private slots:
  void trainsStoresAndReportsTheTables() {
    QTemporaryDir dir;
    const QString model = dir.filePath("globe.yml"), json = dir.filePath("train.json");
    const auto r = runCli(
        {"viewgraph", "train", "--runs", "40", "--seed", "2", "--out", model, "--json", json});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.contains("table 6.1"));
    QVERIFY(r.out.contains("table 6.2"));
    QVERIFY(r.err.contains("recording runs"));  // the progress bar
    QFile jf(json);
    QVERIFY(jf.open(QIODevice::ReadOnly));
    const auto j = QJsonDocument::fromJson(jf.readAll()).object();
    QCOMPARE(j["runs"].toInt(), 40);
    QCOMPARE(j["test_runs"].toInt() + j["train_runs"].toInt(), j["converged_runs"].toInt());
    QVERIFY(j["test_runs"].toInt() >= int(0.3 * j["converged_runs"].toInt()));
    QVERIFY(j["r_with_criteria"].toDouble() > 0.5);
    QVERIFY(j["criterion_correlation"].toObject().contains("C_n"));
    QFile mf(model);
    QVERIFY(mf.open(QIODevice::ReadOnly));
    const auto m = visnav::viewgraph::CostModel::deserialize(mf.readAll().toStdString());
    QVERIFY(m.trained());
    QVERIFY(m.withCriteria());
    QCOMPARE(m.scale(), j["scale_iterations"].toDouble());
  }

  void viewGraphIsStoredWithTheMapAndReadBack() {
    QTemporaryDir dir;
    const QString model = dir.filePath("globe.yml"), db = dir.filePath("visnav.db");
    const auto r = runCli(
        {"viewgraph", "train", "--runs", "150", "--seed", "1", "--out", model, "--database", db});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains("as object set"), qPrintable(r.out));
    auto database =
        visnav::store::Database::open(db.toStdString(), visnav::store::OpenMode::MustExist);
    const auto count = [&](const char* sql) {
      auto q = database.prepare(sql);
      return q.step() ? q.columnInt64(0) : -1;
    };
    QCOMPARE(count("SELECT count(*) FROM views WHERE object_set_id IS NOT NULL"), 199);
    QCOMPARE(count("SELECT count(*) FROM object_views"), 199);
    QCOMPARE(count("SELECT count(*) FROM cost_models WHERE goal_view IS NOT NULL"), 1);
    const auto edges = count("SELECT count(*) FROM view_graph_edges");
    QVERIFY(edges > 0 && edges % 2 == 0);  // both directions of every edge

    // The stored graph against the one computed from the scene and the stored model.
    const auto stored = visnav::app::loadViewGraph(
        database, count("SELECT id FROM object_sets ORDER BY id DESC LIMIT 1"));
    QFile f(model);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const auto trained = visnav::viewgraph::CostModel::deserialize(f.readAll().toStdString());
    const auto scenario = visnav::bench::globeScenario(1);
    const auto fresh = visnav::bench::viewGraph(scenario, trained);
    QCOMPARE(stored.graph.size(), fresh.size());
    QCOMPARE(2 * fresh.edges().size(), std::size_t(edges));
    QCOMPARE(stored.goal, scenario.goal);
    QCOMPARE(stored.graph.view(7).name, fresh.view(7).name);
    QCOMPARE(stored.camera.fx, scenario.camera.fx);
    const auto planStored = visnav::viewgraph::planToGoal(stored.graph, stored.goal);
    const auto planFresh = visnav::viewgraph::planToGoal(fresh, scenario.goal);
    QVERIFY(planStored.costToGoal == planFresh.costToGoal);
    visnav::bench::GlobalServoSettings s;
    s.maxIterations = 1500;
    const auto onStored =
        visnav::bench::runGlobalServo(scenario, stored.graph, planStored, stored.model, s);
    const auto onFresh = visnav::bench::runGlobalServo(scenario, fresh, planFresh, trained, s);
    qInfo("on the stored graph: %s, %d iterations, %d switches; on the fresh one: %d, %d",
          onStored.converged ? "converged" : onStored.failure.c_str(), onStored.iterations,
          onStored.switches, onFresh.iterations, onFresh.switches);
    QVERIFY2(onStored.converged, onStored.failure.c_str());
    QCOMPARE(onStored.iterations, onFresh.iterations);
    QCOMPARE(onStored.sequence, onFresh.sequence);

    // A database that cannot be opened: a clear error naming it.
    const QString bad = dir.filePath("not-a-db.db");
    QFile junk(bad);
    QVERIFY(junk.open(QIODevice::WriteOnly));
    junk.write(QByteArray(4096, 'x'));
    junk.close();
    const auto refused = runCli({"viewgraph", "train", "--runs", "4", "--database", bad});
    QCOMPARE(refused.exitCode, 1);
    QVERIFY2(refused.err.contains("not-a-db.db"), qPrintable(refused.err));
  }

  void badOptionsAreRefusedAndWriteNothing() {
    QTemporaryDir dir;
    const QString model = dir.filePath("m.yml");
    auto r = runCli({"viewgraph", "train", "--held-out", "0.1", "--out", model});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains("--held-out"));
    r = runCli({"viewgraph", "train", "--scene", "moon", "--out", model});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains("moon"));
    QVERIFY(!QFile::exists(model));
    // An output folder that does not exist: a clear error naming the file, no partial file.
    const QString missing = dir.filePath("no/such/folder/m.yml");
    r = runCli({"viewgraph", "train", "--runs", "4", "--out", missing});
    QCOMPARE(r.exitCode, 1);
    QVERIFY(r.err.contains(missing));
    QVERIFY(!QFile::exists(missing));
  }

  void badAlignmentOptionsAreRefusedBeforeTeaching() {
    // Mobile manipulation's options: an unknown product, or --on-table alone, is refused at
    // once (no route taught, no database written), naming the known products.
    QTemporaryDir dir;
    const QString db = dir.filePath("lab.db");
    auto r = runCli({"mission", "--demo", "docking", "--align", "coffee tin", "--database", db});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("'coffee tin'") && r.err.contains("'cereal box'") &&
                 r.err.contains("'tea box'"),
             qPrintable(r.err));
    r = runCli({"mission", "--demo", "docking", "--on-table", "tea box", "--database", db});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--on-table needs --align"), qPrintable(r.err));
    r = runCli({"mission", "--demo", "docking", "--align", "cereal box", "--on-table", "vase",
                "--database", db});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("'vase'") && r.err.contains("'none'"), qPrintable(r.err));
    QVERIFY(!QFile::exists(db));
  }

  void badBenchPartsAndFeaturesAreRefused() {
    QTemporaryDir dir;
    const QString out = dir.filePath("b.json");
    auto r = runCli({"bench", "viewgraph", "--parts", "pose_rendred", "--json", out});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("'pose_rendred'") && r.err.contains("pose_rendered"),
             qPrintable(r.err));
    r = runCli(
        {"bench", "viewgraph", "--parts", "pose_rendered", "--kinds", "surf", "--json", out});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("'surf'") && r.err.contains("orb or sift"), qPrintable(r.err));
    QVERIFY(!QFile::exists(out));
  }
};

QTEST_MAIN(TestViewGraphCli)
#include "test_viewgraph_cli.moc"
