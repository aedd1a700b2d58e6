#include "visnav/mission/mission_run_recorder.h"

#include "visnav/store/mission_repository.h"
#include "visnav/store/statement.h"
#include "visnav/store/store_error.h"

namespace visnav::mission {

store::MissionOutcome outcomeOf(MissionState terminal) {
  if (terminal == MissionState::Done) return store::MissionOutcome::Succeeded;
  if (terminal == MissionState::Aborted) return store::MissionOutcome::Aborted;
  return store::MissionOutcome::Failed;
}

MissionRunRecorder::MissionRunRecorder(store::Database db, std::int64_t mapId)
    : db_(std::move(db)), mapId_(mapId) {}

std::int64_t MissionRunRecorder::begin(const navigation::TopologicalGraph& graph,
                                       std::int64_t goal) {
  store::MissionRepository repo(db_);
  auto tx = db_.beginTransaction();
  const auto mission = repo.findOrCreateMission(mapId_, "to " + graph.describe(goal), goal);
  const auto run = repo.startRun(mission);
  tx.commit();
  return run;
}

void MissionRunRecorder::finish(std::int64_t runId, const FinishedRun& run) {
  store::MissionRepository repo(db_);
  auto tx = db_.beginTransaction();
  for (const auto& e : run.events) repo.appendLog(runId, e.line());
  store::MissionRunNumbers n;
  n.durationSeconds = run.numbers.durationSeconds;
  n.distanceMetres = run.numbers.distanceMetres;
  n.minTtcSeconds = run.numbers.minTtcSeconds;
  repo.setRunNumbers(runId, n);
  repo.finishRun(runId, outcomeOf(run.state));
  tx.commit();
}

std::int64_t MissionRunRecorder::missionOfRun(std::int64_t runId) {
  auto st = db_.prepare("SELECT mission_id FROM mission_runs WHERE id = ?1");
  st.bind(1, runId);
  if (!st.step())
    throw store::StoreError("VisNav database " + db_.path().string() + ": no mission run " +
                            std::to_string(runId));
  return st.columnInt64(0);
}

void MissionRunRecorder::addMeasuredNumbers(std::int64_t runId,
                                            const store::MissionRunNumbers& measured) {
  store::MissionRepository repo(db_);
  auto tx = db_.beginTransaction();
  store::MissionRunNumbers n;
  for (const auto& r : repo.runs(missionOfRun(runId)))
    if (r.id == runId) n = r.numbers;
  auto over = [](auto& field, const auto& value) {
    if (value) field = value;
  };
  over(n.durationSeconds, measured.durationSeconds);
  over(n.distanceMetres, measured.distanceMetres);
  over(n.minTtcSeconds, measured.minTtcSeconds);
  over(n.finalLateralErrorMetres, measured.finalLateralErrorMetres);
  over(n.finalHeadingErrorDegrees, measured.finalHeadingErrorDegrees);
  over(n.collisions, measured.collisions);
  over(n.alignmentObject, measured.alignmentObject);
  over(n.alignmentErrorMm, measured.alignmentErrorMm);
  over(n.alignmentErrorDeg, measured.alignmentErrorDeg);
  repo.setRunNumbers(runId, n);
  tx.commit();
}

}  // namespace visnav::mission
