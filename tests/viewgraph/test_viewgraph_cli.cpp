// `visnav-cli viewgraph train` end to end: the tables' numbers in its JSON, the stored model
// read back by core/viewgraph, and bad options refused with nothing written.

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "visnav/viewgraph/cost_model.h"

namespace {

struct CliRun {
  int exitCode = -1;
  QString out, err;
};

CliRun runCli(const QStringList& args) {
  QProcess p;
  p.start(VISNAV_CLI, args);
  CliRun r;
  if (!p.waitForFinished(120000)) return r;
  r.exitCode = p.exitCode();
  r.out = QString::fromUtf8(p.readAllStandardOutput());
  r.err = QString::fromUtf8(p.readAllStandardError());
  return r;
}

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
};

QTEST_MAIN(TestViewGraphCli)
#include "test_viewgraph_cli.moc"
