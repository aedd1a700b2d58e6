// The headless demo end to end: two lock-step runs give identical results (rendered frames
// included), and visnav-cli stops safely on SIGINT and refuses bad input with clear messages.

#include <QtTest>
#include <csignal>
#include <fstream>
#include <nlohmann/json.hpp>

#include "demo.h"
#include "visnav_build_paths.h"

using namespace visnav;

namespace {

const std::string kSource = visnav::build_paths::sourceDir();
const std::string kShortScript = kSource + "/tests/demo/short_drive.json";

nlohmann::json deterministicPart(nlohmann::json j) {
  for (const char* key : app::kDemoRunDependentKeys) j.erase(key);
  return j;
}

struct CliResult {
  int exitCode = -1;
  QString out, err;
};

CliResult runCli(const QStringList& args, const QString& dataHome, int interruptAfterMs = -1) {
  QProcess p;
  auto env = QProcessEnvironment::systemEnvironment();
  env.insert("XDG_DATA_HOME", dataHome);
  p.setProcessEnvironment(env);
  p.start(visnav::build_paths::cli(), args);
  p.waitForStarted();
  if (interruptAfterMs >= 0) {
    QTest::qWait(interruptAfterMs);
    ::kill(static_cast<pid_t>(p.processId()), SIGINT);
  }
  p.waitForFinished(60000);
  return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()),
          QString::fromUtf8(p.readAllStandardError())};
}

}  // namespace

class TestDemo : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;

 private slots:
  void lockStepRunsAreIdentical() {
    app::DemoOptions o;
    o.driveScript = kShortScript;
    o.database = tmp_.filePath("demo.db").toStdString();
    const auto a = app::runDemo(o);
    const auto b = app::runDemo(o);
    QCOMPARE(QString::fromStdString(deterministicPart(a).dump()),
             QString::fromStdString(deterministicPart(b).dump()));
    // It really drove and rendered: both cameras every cycle, an arc to the left.
    QCOMPARE(a["cycles"].get<int>(), 90);  // 2.5 s script + 0.5 s settle at 30 Hz
    QCOMPARE(a["frames_rendered"].get<int>(), 180);
    QVERIFY(a["distance_driven_m"].get<double>() > 0.6);
    QVERIFY(a["final_ground_truth"]["x"].get<double>() > 0.0);
    QCOMPARE(a["collisions"].get<int>(), 0);
    QVERIFY(a["last_frame_digest"].contains("pantilt") && a["last_frame_digest"].contains("omni"));
    QCOMPARE(a["stop_reason"].get<std::string>(), std::string());
    // A different seed changes the odometry noise, not the true path.
    o.session.seed = 2;
    const auto c = app::runDemo(o);
    QVERIFY(c["final_odometry"] != a["final_odometry"]);
    QCOMPARE(c["final_ground_truth"], a["final_ground_truth"]);
  }

  void cliVersionAndJson() {
    auto r = runCli({"--version"}, tmp_.path());
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.contains("visnav-cli ") && r.out.contains("OpenCV"));
    const QString json = tmp_.filePath("out.json");
    r = runCli({"demo", "--drive-script", QString::fromStdString(kShortScript), "--json", json},
               tmp_.path());
    QCOMPARE(r.exitCode, 0);
    std::ifstream in(json.toStdString());
    const auto j = nlohmann::json::parse(in);
    for (const char* key : {"final_odometry", "final_ground_truth", "distance_driven_m",
                            "frames_rendered", "mean_cycle_ms", "p99_cycle_ms"})
      QVERIFY2(j.contains(key), key);
    // The default database was created on first start under XDG_DATA_HOME.
    QVERIFY(QFile::exists(tmp_.filePath("VisNav/visnav/visnav.db")));
  }

  void sigintStopsSafely() {
    const QString json = tmp_.filePath("interrupted.json");
    const auto r = runCli({"demo", "--realtime", "--no-render", "--json", json}, tmp_.path(), 1500);
    QCOMPARE(r.exitCode, 3);  // ended in a latched stop
    QVERIFY2(r.err.contains("emergency stop"), qPrintable(r.err));
    std::ifstream in(json.toStdString());
    const auto j = nlohmann::json::parse(in);
    QCOMPARE(j["stop_reason"].get<std::string>(), std::string("emergency stop"));
    QVERIFY(j["sim_time_s"].get<double>() < 5.0);  // did not run the 32 s script to the end
  }

  void malformedWorldIsRejectedNamingFileAndField() {
    const QString world = tmp_.filePath("broken-world.json");
    QFile f(world);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"format": "visnav-world", "version": 1, "walls": [{"a": [0, 0], "b": "north"}]})");
    f.close();
    const auto r = runCli({"demo", "--world", world, "--no-render"}, tmp_.path());
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("broken-world.json") && r.err.contains("walls[0].b"),
             qPrintable(r.err));
  }

  void foreignDatabaseIsRefusedUnmodified() {
    const QString db = tmp_.filePath("notes.txt");
    QFile f(db);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("my lab notes, not a database\n");
    f.close();
    const auto before = QFileInfo(db).lastModified();
    const auto r = runCli({"demo", "--database", db, "--no-render"}, tmp_.path());
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("notes.txt"), qPrintable(r.err));
    QFile g(db);
    QVERIFY(g.open(QIODevice::ReadOnly));
    QCOMPARE(g.readAll(), QByteArray("my lab notes, not a database\n"));
    QCOMPARE(QFileInfo(db).lastModified(), before);
  }

  void badDriveScriptNamesField() {
    const QString script = tmp_.filePath("bad-script.json");
    QFile f(script);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(
        R"({"format": "visnav-drive-script", "version": 1, "segments": [{"duration": 1, "v": 40}]})");
    f.close();
    const auto r = runCli({"demo", "--drive-script", script, "--no-render"}, tmp_.path());
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("bad-script.json: segments[0].v"), qPrintable(r.err));
  }
};

QTEST_GUILESS_MAIN(TestDemo)
#include "test_demo.moc"
