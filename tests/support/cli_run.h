#pragma once
// Runs the build's visnav-cli executable (visnav::build_paths::cli()) with arguments and collects
// its exit code and output, for the tests of its commands.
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

}  // namespace visnav::testing
