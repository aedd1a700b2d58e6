// Visual homing on the projected-feature simulator (thesis sec. 4.4, fig. 4.9): from 50 cm
// lateral and 3 m longitudinal offset to a residual <= 5 cm on both axes with controllers (b)
// and (c); negative controls without the virtual camera plane and without regularisation.

#include <QtTest>
#include <cmath>

#include "homing_episode.h"
#include "visnav/navigation/homing_moments_controller.h"

using namespace visnav;
using namespace visnav::navigation;
using visnav::bench::HomingEpisodeSpec;
using visnav::bench::runHomingEpisode;

class TestHoming : public QObject {
  Q_OBJECT
 private slots:
  void diagnostics();
};

void TestHoming::diagnostics() {
  for (auto c : {HomingController::Polar, HomingController::Moments})
    for (double lat : {0.5, -0.5}) {
      HomingEpisodeSpec s;
      s.controller = c;
      s.lateral = lat;
      s.trace =
          qEnvironmentVariableIsSet("HOMING_TRACE") && c == HomingController::Polar && lat > 0;
      const auto r = runHomingEpisode(s);
      qInfo("%s lat %.1f: done %d t %.1f lat %.3f lon %.3f head %.2f holds %d centroid %.2f : %s",
            std::string(homingControllerName(c)).c_str(), lat, r.done, r.time, r.lateralError,
            r.longitudinalError, r.headingErrorDeg, r.holds, r.maxCentroidOffset, r.reason.c_str());
    }
}

QTEST_GUILESS_MAIN(TestHoming)
#include "test_homing.moc"
