// `visnav-cli record` / `replay` end to end (docs/cli.md): a 1.5 s recording, its replay
// reproduces the commands (--check exits 0, JSON max |diff| 0), a changed gain does not
// (--check exits 3), and bad input exits with a message naming what is wrong. Ctrl-C (SIGINT)
// ends a recording cleanly: the index ends with its "end" line and the replay reads it (a
// SIGKILL, the control, leaves no "end" line).

#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <csignal>

#include "../support/cli_run.h"
#include "visnav_build_paths.h"

using visnav::testing::runCli;

namespace {

QJsonObject readJson(const QString& file) {
  QFile f(file);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QJsonDocument::fromJson(f.readAll()).object();
}

}  // namespace

class TestRecordCli : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

 private slots:
  void recordThenReplay() {
    const QString folder = dir_.filePath("run");
    const QString recJson = dir_.filePath("record.json");
    auto r = runCli({"record", folder, "--seconds", "1.5", "--seed", "2", "--json", recJson});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains("0 dropped"), qPrintable(r.out));
    const auto rec = readJson(recJson);
    QVERIFY(rec["bytes"].toDouble() > 1e6);
    QCOMPARE(rec["frames_dropped"].toInt(), 0);

    const QString out = dir_.filePath("replay.json");
    r = runCli({"replay", folder, "--json", out, "--check"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.out + r.err));
    auto j = readJson(out);
    QVERIFY(j["reproduced"].toBool());
    QCOMPARE(j["max_abs_diff"].toObject()["omega"].toDouble(), 0.0);
    QVERIFY(j["twist_commands_compared"].toInt() >= 45);
    QVERIFY(j["replay_fps"].toDouble() > 0);

    // Negative control: another k_y recomputes other commands; --check says so.
    r = runCli({"replay", folder, "--lateral-gain", "5", "--json", out, "--check"});
    QCOMPARE(r.exitCode, 3);
    j = readJson(out);
    QVERIFY(!j["reproduced"].toBool());
    QVERIFY(j["max_abs_diff"].toObject()["omega"].toDouble() > 0.01);

    // The folder is not empty now: refused, nothing overwritten.
    r = runCli({"record", folder, "--seconds", "1"});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("not empty"), qPrintable(r.err));
    QVERIFY(QFile::exists(folder + "/manifest.json"));
  }

  void dockingRecordThenReplay() {
    // The docking leg, 4 s of it (not docked yet): the homing controller and gaze recompute.
    const QString folder = dir_.filePath("dock");
    auto r = runCli({"record", folder, "--run", "docking", "--seconds", "4"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains("docking") && r.out.contains("0 dropped"), qPrintable(r.out));
    const QString out = dir_.filePath("dock-replay.json");
    r = runCli({"replay", folder, "--json", out, "--check"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.out + r.err));
    auto j = readJson(out);
    QVERIFY(j["reproduced"].toBool());
    QCOMPARE(j["controller"].toString(), QString("docking homing (a)"));
    QVERIFY(j["controller_steps_compared"].toInt() >= 35);
    // Negative control: another k1 (eq. 4.14) drives another v.
    r = runCli({"replay", folder, "--set", "k1=0.45", "--json", out, "--check"});
    QCOMPARE(r.exitCode, 3);
    j = readJson(out);
    QCOMPARE(j["controller_settings"].toObject()["k1"].toDouble(), 0.45);
    QVERIFY(j["max_abs_diff"].toObject()["v"].toDouble() > 0.01);
    // A setting the controller does not have, and the corridor's gains: refused, named.
    r = runCli({"replay", folder, "--set", "k2=1"});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("no number \"k2\""), qPrintable(r.err));
    r = runCli({"replay", folder, "--lateral-gain", "2"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("is a docking run"), qPrintable(r.err));
  }

  /// Starts a long recording, waits for some index lines, sends `signal`; returns the last
  /// index line and the exit code.
  std::pair<QJsonObject, int> interruptedRecording(const QString& name, int signal) {
    const QString folder = dir_.filePath(name);
    QProcess p;
    p.start(visnav::build_paths::cli(), {"record", folder, "--seconds", "600"});
    if (!p.waitForStarted(10000)) return {{}, -1};
    QFile index(folder + "/index.jsonl");
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < 60000 && (!index.exists() || index.size() < 20000)) QTest::qWait(100);
    ::kill(pid_t(p.processId()), signal);
    if (!p.waitForFinished(60000)) return {{}, -2};
    std::printf("%s", p.readAllStandardOutput().constData());
    if (!index.open(QIODevice::ReadOnly)) return {{}, -3};
    const auto lines = index.readAll().trimmed().split('\n');
    return {QJsonDocument::fromJson(lines.last()).object(),
            p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -signal};
  }

  void sigintEndsTheRecordingCleanly() {
    auto [last, code] = interruptedRecording("interrupted", SIGINT);
    QCOMPARE(code, 0);
    QCOMPARE(last["type"].toString(), QString("end"));
    QCOMPARE(last["dropped_frames"].toInt(), 0);
    // readable by replay, and the recomputed commands are the recorded ones
    const QString out = dir_.filePath("interrupted.json");
    auto r = runCli({"replay", dir_.filePath("interrupted"), "--json", out, "--check"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.out + r.err));
    const auto j = readJson(out);
    QVERIFY(j["reproduced"].toBool());
    QVERIFY(j["twist_commands_compared"].toInt() > 5);
    // Negative control: a SIGKILL cannot be handled; the index has no "end" line.
    auto [killed, killedCode] = interruptedRecording("killed", SIGKILL);
    QCOMPARE(killedCode, -SIGKILL);
    QVERIFY(killed["type"].toString() != QString("end"));
  }

  void badInput() {
    auto r = runCli({"replay", dir_.filePath("nothing")});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("no such folder"), qPrintable(r.err));
    r = runCli({"replay", dir_.filePath("run"), "--speed", "9"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--speed must be 0.25-8"), qPrintable(r.err));
    r = runCli({"replay", dir_.filePath("run"), "--seek", "soon"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--seek soon: expected a number"), qPrintable(r.err));
    r = runCli({"record"});
    QCOMPARE(r.exitCode, 2);
  }
};

QTEST_MAIN(TestRecordCli)
#include "test_record_cli.moc"
