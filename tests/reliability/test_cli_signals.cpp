// SIGINT and SIGTERM to `visnav-cli demo --realtime`: the engine latches the emergency stop
// (actuators zeroed in that cycle, tests/engine emergencyStopZeroesWithinOneCycle), shuts down
// and the process exits by itself with code 3 ("ended in a latched stop") and a JSON summary,
// promptly, not killed by the signal.

#include <signal.h>

#include <QElapsedTimer>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <fstream>
#include <nlohmann/json.hpp>

class TestCliSignals : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;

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
    auto env = QProcessEnvironment::systemEnvironment();
    env.insert("XDG_DATA_HOME", tmp_.path());
    p.setProcessEnvironment(env);
    p.start(VISNAV_CLI, {"demo", "--realtime", "--no-render", "--json", json});
    QVERIFY(p.waitForStarted());
    QTest::qWait(1200);
    QCOMPARE(p.state(), QProcess::Running);
    QElapsedTimer since;
    since.start();
    ::kill(static_cast<pid_t>(p.processId()), sig);
    QVERIFY(p.waitForFinished(10000));
    const qint64 ms = since.elapsed();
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
};

QTEST_GUILESS_MAIN(TestCliSignals)
#include "test_cli_signals.moc"
