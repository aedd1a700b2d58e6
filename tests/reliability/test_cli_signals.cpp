// SIGINT and SIGTERM to `visnav-cli demo --realtime`: the engine latches the emergency stop
// (actuators zeroed in that cycle, tests/engine emergencyStopZeroesWithinOneCycle), shuts down
// and the process exits by itself with code 3 ("ended in a latched stop") and a JSON summary,
// promptly, not killed by the signal. A command with nothing to stop (`bench engine`, a simulated
// engine) ends at once on the signal with 128 + its number and writes no result.

#include <signal.h>

#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <fstream>
#include <nlohmann/json.hpp>

#include "visnav_build_paths.h"

class TestCliSignals : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;

  /// Starts visnav-cli with `args` (its data in the temporary folder), waits `settleMs`, sends
  /// `sig` and returns the milliseconds until it exited (-1: still running after 10 s).
  qint64 signalAfter(QProcess& p, const QStringList& args, int settleMs, int sig) {
    auto env = QProcessEnvironment::systemEnvironment();
    env.insert("XDG_DATA_HOME", tmp_.path());
    p.setProcessEnvironment(env);
    p.start(visnav::build_paths::cli(), args);
    if (!p.waitForStarted()) return -1;
    QTest::qWait(settleMs);
    if (p.state() != QProcess::Running) return -1;
    QElapsedTimer since;
    since.start();
    ::kill(static_cast<pid_t>(p.processId()), sig);
    return p.waitForFinished(10000) ? since.elapsed() : -1;
  }

 private slots:
  void signalStopsDemoCleanly_data() {
    QTest::addColumn<int>("sig");
    QTest::newRow("SIGINT") << int(SIGINT);
    QTest::newRow("SIGTERM") << int(SIGTERM);
  }

  void signalStopsDemoCleanly() {
    QFETCH(int, sig);
    const QString json = tmp_.filePath(QString("signal-%1.json").arg(sig));
    QProcess p;
    const qint64 ms =
        signalAfter(p, {"demo", "--realtime", "--no-render", "--json", json}, 1200, sig);
    QVERIFY(ms >= 0);
    qInfo("signal %d: exited %lld ms after the signal", sig, static_cast<long long>(ms));
    QCOMPARE(p.exitStatus(), QProcess::NormalExit);  // handled, not killed by the signal
    QCOMPARE(p.exitCode(), 3);
    QVERIFY2(ms < 1000, qPrintable(QString::number(ms)));
    const QString err = QString::fromUtf8(p.readAllStandardError());
    QVERIFY2(err.contains("signal received: emergency stop"), qPrintable(err));
    std::ifstream in(json.toStdString());
    const auto j = nlohmann::json::parse(in);
    QCOMPARE(j["stop_reason"].get<std::string>(), std::string("emergency stop"));
    QVERIFY(j["sim_time_s"].get<double>() < 5.0);
  }

  void signalEndsABenchAtOnce() {
    // 3000 cycles at 30 Hz would take 100 s of wall time.
    const QString json = tmp_.filePath("bench-signal.json");
    QProcess p;
    const qint64 ms =
        signalAfter(p, {"bench", "engine", "--cycles", "3000", "--json", json}, 1500, SIGINT);
    QVERIFY(ms >= 0);
    qInfo("bench: exited %lld ms after SIGINT, code %d", static_cast<long long>(ms), p.exitCode());
    QCOMPARE(p.exitStatus(), QProcess::NormalExit);
    QCOMPARE(p.exitCode(), 128 + SIGINT);
    QVERIFY2(ms < 1000, qPrintable(QString::number(ms)));
    QVERIFY2(QString::fromUtf8(p.readAllStandardError()).contains("bench interrupted"),
             "no message");
    QVERIFY(!QFile::exists(json));
    QVERIFY(!QFile::exists(json + ".tmp"));
  }
};

QTEST_GUILESS_MAIN(TestCliSignals)
#include "test_cli_signals.moc"
