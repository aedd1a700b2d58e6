// `visnav-cli servo` end to end on the shipped scenarios (resources/scenarios): the JSON numbers
// of the issue's set-ups, the trace, and defensive scenario parsing.

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include "../support/cli_run.h"
#include "visnav_build_paths.h"

using visnav::testing::runCliWithJson;

namespace {

QString scenario(const char* name) {
  return QString(visnav::build_paths::sourceDir()) + "/resources/scenarios/" + name;
}

}  // namespace

class TestServoCli : public QObject {
  Q_OBJECT

 private slots:
  void thesis6Dof() {
    QTemporaryDir dir;
    const QString out = dir.filePath("6dof.json");
    const auto r = runCliWithJson({"servo", "--scenario", scenario("thesis-6dof.json"),
                                   "--controller", "moments", "--json", out},
                                  out);
    QCOMPARE(r.exitCode, 0);
    const auto& j = r.json;
    qInfo("thesis-6dof moments: converged %d at %d, residual %.3f mm %.3f deg",
          j["converged"].toBool(), j["iterations"].toInt(), j["residual_mm"].toDouble(),
          j["residual_deg"].toDouble());
    QVERIFY(j["converged"].toBool());
    QVERIFY(j["iterations"].toInt() > 0);
    QVERIFY(j["residual_mm"].toDouble() <= 1.0);
    QVERIFY(j["residual_deg"].toDouble() <= 0.2);
    QVERIFY(j.contains("max_distance_growth"));
    const auto trace = j["trace"].toArray();
    QCOMPARE(trace.size(), j["iterations_run"].toInt());
    const auto first = trace.first().toObject();
    QCOMPARE(first["task"].toArray().size(), 6);
    QCOMPARE(first["features"].toArray().size(), 6);
    QCOMPARE(first["twist"].toArray().size(), 6);
    QVERIFY(first["matches"].toInt() > 50);
    // the oracle's start error is the scenario's offset (mm)
    QVERIFY(std::abs(first["task"].toArray()[1].toDouble() - 400.0) < 1e-6 * 400.0 + 1e-3);

    const QString vp = dir.filePath("vp.json");
    const auto v = runCliWithJson({"servo", "--scenario", scenario("thesis-6dof.json"),
                                   "--controller", "virtual-plane", "--json", vp, "--no-trace"},
                                  vp);
    qInfo("thesis-6dof virtual plane: converged %d at %d, residual %.3f mm %.4f deg",
          v.json["converged"].toBool(), v.json["iterations"].toInt(),
          v.json["residual_mm"].toDouble(), v.json["residual_deg"].toDouble());
    QCOMPARE(v.exitCode, 0);
    QCOMPARE(v.json["controller"].toString(), QString("virtual-plane"));
    QVERIFY(v.json["residual_mm"].toDouble() <= 0.5);
    QVERIFY(v.json["residual_deg"].toDouble() <= 0.05);
    QVERIFY(!v.json.contains("trace"));
  }

  void retreat170() {
    QTemporaryDir dir;
    const QString m = dir.filePath("m.json");
    const auto r =
        runCliWithJson({"servo", "--scenario", scenario("retreat-170.json"), "--json", m}, m);
    qInfo("retreat-170 moments: converged %d, growth %.3f", r.json["converged"].toBool(),
          r.json["max_distance_growth"].toDouble());
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.json["converged"].toBool());
    QVERIFY(r.json["max_distance_growth"].toDouble() <= 0.05);
    const QString i = dir.filePath("i.json");
    const auto b = runCliWithJson({"servo", "--scenario", scenario("retreat-170.json"),
                                   "--controller", "ibvs", "--ibvs-depth", "current", "--json", i},
                                  i);
    qInfo("retreat-170 IBVS current depth: converged %d, growth %.3f", b.json["converged"].toBool(),
          b.json["max_distance_growth"].toDouble());
    QCOMPARE(b.json["controller"].toString(), QString("ibvs-current-depth"));
    QVERIFY(b.json["max_distance_growth"].toDouble() >= 0.5);  // negative control: retreat
    QCOMPARE(b.exitCode, 3);                                   // not converged
    QCOMPARE(b.json["trace"].toArray().first().toObject()["features"].toArray().size(), 6);
  }

  void badScenariosNameFileAndField() {
    QTemporaryDir dir;
    const auto write = [&](const char* name, const char* text) {
      QFile f(dir.filePath(name));
      f.open(QIODevice::WriteOnly);
      f.write(text);
      return f.fileName();
    };
    const auto unknown = write("unknown.json", R"({"start": {"offset": [0,0,0]}, "gian": {}})");
    auto r = runCliWithJson({"servo", "--scenario", unknown}, {});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("unknown.json") && r.err.contains("'gian'"), qPrintable(r.err));
    const auto badType =
        write("type.json", R"({"start": {"offset": [0,0,"x"]}, "noise": {"pixel_std": -1}})");
    r = runCliWithJson({"servo", "--scenario", badType}, {});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("type.json") && r.err.contains("start.offset[2]"), qPrintable(r.err));
    const auto noStart = write("nostart.json", R"({"seed": 3})");
    r = runCliWithJson({"servo", "--scenario", noStart}, {});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("'start'"), qPrintable(r.err));
    r = runCliWithJson({"servo", "--scenario", scenario("thesis-6dof.json"), "--controller", "pid"},
                       {});
    QCOMPARE(r.exitCode, 2);
  }
};

QTEST_GUILESS_MAIN(TestServoCli)
#include "test_servo_cli.moc"
