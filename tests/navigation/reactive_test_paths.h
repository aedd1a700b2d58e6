#pragma once
// Paths of the rendered reactive-layer tests (tests/navigation/test_reactive_*.cpp).

#include <QTemporaryDir>
#include <QtTest>

#include "reactive_scenes.h"
#include "visnav_build_paths.h"

namespace visnav::test {

inline bench::ReactivePaths reactivePaths(const QTemporaryDir& dir) {
  return {visnav::build_paths::sourcePath("/resources/worlds/default.json"),
          visnav::build_paths::sourcePath("/resources/textures"), dir.path().toStdString()};
}

/// One line per navigation step with a layer change, for the log of a failing run.
inline void logRun(const char* what, const bench::ReactiveRun& r) {
  std::string last;
  for (const auto& s : r.trace) {
    if (s.layer == last) continue;
    last = s.layer;
    qInfo("%s t %.1f x %.2f z %.2f theta %.0f deg clearance %.2f: %s: %s", what, s.time, s.x, s.z,
          s.theta * 57.2958, s.clearance, s.layer.c_str(), s.reason.c_str());
  }
  qInfo(
      "%s: %.1f s, collided %d (odometry flag %d), min clearance %.3f m, final x %.2f z %.2f "
      "theta %.0f deg",
      what, r.seconds, int(r.collided), int(r.odometryCollision), r.minClearance, r.x, r.z,
      r.theta * 57.2958);
}

}  // namespace visnav::test
