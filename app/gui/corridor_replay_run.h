#pragma once
// The replay panel's runs in the application: corridor centering (sec. 3.3.1, eq. 3.1)
// recomputing on a recording through bench::openCorridorReplay — the same replay as
// `visnav-cli replay`. A recording without a corridor-centering run in its manifest is refused
// with a message naming the manifest.

#include "replay_run.h"

namespace visnav::app {

ui::ReplayRunFactory corridorReplayRuns();

}  // namespace visnav::app
