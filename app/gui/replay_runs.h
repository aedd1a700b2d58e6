#pragma once
// The replay panel's runs in the application: the recording's controller recomputing on it —
// corridor centering (sec. 3.3.1, eq. 3.1) through bench::openCorridorReplay, or the docking
// run's homing controller (a) with gaze control (sec. 4.4.1) through bench::openDockingReplay —
// the same replays as `visnav-cli replay`. A recording of another controller is refused with a
// message naming the manifest.

#include "replay_run.h"

namespace visnav::app {

ui::ReplayRunFactory replayRuns();

}  // namespace visnav::app
