#pragma once
// Runs the build's visnav-cli executable (visnav::build_paths::cli()) with arguments and collects
// its exit code and output, for the tests of its commands.
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QString>
#include <QStringList>

#include "visnav_build_paths.h"

namespace visnav::testing {

struct CliRun {
  int exitCode = -1;  ///< -1: did not finish within the timeout
  QString out, err;
};

inline CliRun runCli(const QStringList& args, int timeoutMs = 120000) {
  QProcess p;
  p.start(visnav::build_paths::cli(), args);
  CliRun r;
  if (!p.waitForFinished(timeoutMs)) return r;
  r.exitCode = p.exitCode();
  r.out = QString::fromUtf8(p.readAllStandardOutput());
  r.err = QString::fromUtf8(p.readAllStandardError());
  return r;
}

struct CliJsonRun : CliRun {
  QJsonObject json;  ///< what the command wrote to its --json file; empty when it wrote none
};

/// runCli, then the JSON object the command wrote to `jsonOut` (its --json argument).
inline CliJsonRun runCliWithJson(const QStringList& args, const QString& jsonOut,
                                 int timeoutMs = 120000) {
  CliJsonRun r;
  static_cast<CliRun&>(r) = runCli(args, timeoutMs);
  QFile f(jsonOut);
  if (r.exitCode != -1 && !jsonOut.isEmpty() && f.open(QIODevice::ReadOnly))
    r.json = QJsonDocument::fromJson(f.readAll()).object();
  return r;
}

}  // namespace visnav::testing
