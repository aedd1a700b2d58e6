#pragma once
// Stores every mission run through the store's MissionRepository: a mission per goal ("to node
// 12 'dock'", created once per map), a run row when the run starts (so a crash leaves a run
// without end), and at its end, in one transaction, the log, the numbers (schema 4) and the
// outcome. Numbers only the simulator knows (final errors, collisions) are added afterwards by
// whoever reads the SimulatorOracle (the CLI, tests) with addMeasuredNumbers().

#include <cstdint>
#include <string>

#include "visnav/mission/mission_executor.h"
#include "visnav/store/database.h"
#include "visnav/store/mission_records.h"

namespace visnav::mission {

/// Done -> succeeded, Aborted -> aborted, anything else -> failed.
store::MissionOutcome outcomeOf(MissionState terminal);

class MissionRunRecorder {
 public:
  /// `db`: a connection of its own for the thread that calls begin/finish.
  MissionRunRecorder(store::Database db, std::int64_t mapId);

  /// A run towards `goal` started now; returns its run id. StoreError on failure.
  std::int64_t begin(const navigation::TopologicalGraph& graph, std::int64_t goal);
  /// Log lines, numbers and outcome of the finished run, in one transaction.
  void finish(std::int64_t runId, const FinishedRun& run);
  /// Overlay measured numbers (the non-null fields of `measured`) on the stored ones.
  void addMeasuredNumbers(std::int64_t runId, const store::MissionRunNumbers& measured);

  store::Database& database() { return db_; }
  std::int64_t mapId() const { return mapId_; }

 private:
  store::Database db_;
  std::int64_t mapId_ = 0;
  std::int64_t missionOfRun(std::int64_t runId);
};

}  // namespace visnav::mission
