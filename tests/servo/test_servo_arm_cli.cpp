// `visnav-cli servo` with the camera on a simulated arm ("camera": "arm6" | "katana5" or
// camera.mount, docs/servo-scenarios.md): the shipped thesis-4dof-<arm> scenarios, the
// non-executable twist in the JSON (negative control: ~0 on the 6-DOF arm), and defensive parsing
// of the new fields.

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

QString writeScenario(const QTemporaryDir& dir, const char* name, const QByteArray& text) {
  const QString file = dir.filePath(name);
  QFile f(file);
  f.open(QIODevice::WriteOnly);
  f.write(text);
  return file;
}

}  // namespace

class TestServoArmCli : public QObject {
  Q_OBJECT

 private slots:
  void arm6ExecutesEverything() {
    QTemporaryDir dir;
    const QString out = dir.filePath("arm6.json");
    const auto r = runCliWithJson(
        {"servo", "--scenario", scenario("thesis-4dof-arm6.json"), "--json", out}, out);
    QCOMPARE(r.exitCode, 0);
    const auto& j = r.json;
    const auto ne = j["non_executable"].toObject();
    qInfo(
        "thesis-4dof on arm6 (40 ms latency): converged at %d, residual %.3f mm %.3f deg, "
        "max non-executable %.2e m/s %.2e rad/s",
        j["iterations"].toInt(), j["residual_mm"].toDouble(), j["residual_deg"].toDouble(),
        ne["max_linear"].toDouble(), ne["max_angular"].toDouble());
    QCOMPARE(j["mount"].toString(), QString("arm6"));
    QVERIFY(j["converged"].toBool());
    QVERIFY(j["residual_mm"].toDouble() < 0.5 && j["residual_deg"].toDouble() < 0.5);
    QVERIFY(j["start_pose_error_mm"].toDouble() < 1e-3);
    QVERIFY(ne["max_linear"].toDouble() < 1e-9 && ne["max_angular"].toDouble() < 1e-9);
    QCOMPARE(ne["iterations"].toInt(), 0);
  }

  void katana5ReportsMissingDof() {
    QTemporaryDir dir;
    const QString out = dir.filePath("katana.json");
    const auto r = runCliWithJson(
        {"servo", "--scenario", scenario("thesis-4dof-katana5.json"), "--json", out}, out);
    const auto& j = r.json;
    const auto ne = j["non_executable"].toObject();
    qInfo(
        "thesis-4dof on katana5: exit %d, converged %d at %d, residual %.3f mm %.3f deg, start "
        "pose error %.2f mm, non-executable in %d iterations, max %.2e m/s %.2e rad/s",
        r.exitCode, j["converged"].toBool(), j["iterations"].toInt(), j["residual_mm"].toDouble(),
        j["residual_deg"].toDouble(), j["start_pose_error_mm"].toDouble(), ne["iterations"].toInt(),
        ne["max_linear"].toDouble(), ne["max_angular"].toDouble());
    QCOMPARE(j["mount"].toString(), QString("katana5"));
    QVERIFY(ne["iterations"].toInt() > 10);
    QVERIFY(ne["max_linear"].toDouble() > 1e-4);
    // the trace names the components per iteration
    int named = 0;
    for (const auto& it : j["trace"].toArray()) {
      const auto o = it.toObject();
      if (o.contains("non_executable_axes")) {
        QCOMPARE(o["non_executable"].toArray().size(), 6);
        QVERIFY(!o["non_executable_axes"].toString().isEmpty());
        ++named;
      }
    }
    QCOMPARE(named, ne["iterations"].toInt());
  }

  void badArmFields() {
    QTemporaryDir dir;
    const QByteArray base = R"({"start": {"offset": [0.01, 0, 0]}, )";
    struct Case {
      const char* body;
      const char* field;
    };
    for (const Case& c :
         {Case{R"("camera": "arm7"})", "field 'camera'"},
          Case{R"("camera": {"mount": "katana6"}})", "field 'camera.mount'"},
          Case{R"("camera": "arm6", "arm": {"latency_ms": 40, "latency_iterations": 1}})",
               "field 'arm.latency_ms'"},
          Case{R"("camera": "arm6", "arm": {"latency_ms": -1}})", "field 'arm.latency_ms'"},
          Case{R"("camera": "arm6", "arm": {"lag": 1}})", "field 'arm.lag'"}}) {
      const QString file = writeScenario(dir, "bad.json", base + c.body);
      const auto r = runCliWithJson({"servo", "--scenario", file}, {});
      QCOMPARE(r.exitCode, 1);
      QVERIFY2(r.err.contains(c.field), qPrintable(r.err));
    }
  }
};

QTEST_GUILESS_MAIN(TestServoArmCli)
#include "test_servo_arm_cli.moc"
