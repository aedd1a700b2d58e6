// MissionRepository: missions (a goal node on a map) and their runs.

#include "visnav/store/mission_repository.h"

#include "map_rows.h"
#include "write_scope.h"

namespace visnav::store {
namespace {

constexpr std::string_view kNow = "strftime('%Y-%m-%dT%H:%M:%fZ', 'now')";

MissionRecord readMission(const Statement& st) {
  return {st.columnInt64(0), st.columnInt64(1), st.columnText(2), st.columnInt64(3),
          st.columnText(4)};
}

}  // namespace

std::int64_t MissionRepository::createMission(std::int64_t mapId, std::string_view name,
                                              std::int64_t goalNode) {
  detail::WriteScope scope(db_.handle());
  auto goal = db_.prepare("SELECT map_id FROM nodes WHERE id = ?1");
  goal.bind(1, goalNode);
  if (!goal.step() || goal.columnInt64(0) != mapId) {
    throw StoreError("VisNav database " + db_.path().string() + ": mission \"" + std::string(name) +
                     "\": goal node " + std::to_string(goalNode) + " is not a node of map " +
                     std::to_string(mapId));
  }
  try {
    db_.prepare("INSERT INTO missions(map_id, name, goal_node) VALUES (?1, ?2, ?3)")
        .bind(1, mapId)
        .bind(2, name)
        .bind(3, goalNode)
        .run();
  } catch (const StoreError& e) {
    if (!detail::isConstraintError(e)) throw;
    throw StoreError("VisNav database " + db_.path().string() + ": map " + std::to_string(mapId) +
                         " has a mission named \"" + std::string(name) +
                         "\" already (or the name is empty)",
                     e.sqliteCode());
  }
  const auto id = sqlite3_last_insert_rowid(db_.handle());
  scope.commit();
  return id;
}

std::optional<MissionRecord> MissionRepository::findMission(std::int64_t missionId) const {
  auto st = db_.prepare(
      "SELECT id, map_id, name, ifnull(goal_node, 0), created_at FROM missions WHERE id = ?1");
  st.bind(1, missionId);
  if (!st.step()) return std::nullopt;
  return readMission(st);
}

std::vector<MissionRecord> MissionRepository::missions(std::int64_t mapId) const {
  auto st = db_.prepare(
      "SELECT id, map_id, name, ifnull(goal_node, 0), created_at FROM missions "
      "WHERE map_id = ?1 ORDER BY name");
  st.bind(1, mapId);
  std::vector<MissionRecord> out;
  while (st.step()) out.push_back(readMission(st));
  return out;
}

void MissionRepository::renameMission(std::int64_t missionId, std::string_view name) {
  detail::WriteScope scope(db_.handle());
  db_.prepare("UPDATE missions SET name = ?2 WHERE id = ?1").bind(1, missionId).bind(2, name).run();
  if (sqlite3_changes(db_.handle()) == 0) detail::throwMissing(db_, "mission", missionId);
  scope.commit();
}

void MissionRepository::setGoal(std::int64_t missionId, std::int64_t goalNode) {
  const auto mission = findMission(missionId);
  if (!mission) detail::throwMissing(db_, "mission", missionId);
  detail::WriteScope scope(db_.handle());
  db_.prepare(
         "UPDATE missions SET goal_node = ?2 WHERE id = ?1 AND "
         "(SELECT map_id FROM nodes WHERE id = ?2) = map_id")
      .bind(1, missionId)
      .bind(2, goalNode)
      .run();
  if (sqlite3_changes(db_.handle()) == 0) {
    throw StoreError("VisNav database " + db_.path().string() + ": mission " +
                     std::to_string(missionId) + ": goal node " + std::to_string(goalNode) +
                     " is not a node of map " + std::to_string(mission->mapId));
  }
  scope.commit();
}

void MissionRepository::deleteMission(std::int64_t missionId) {
  detail::WriteScope scope(db_.handle());
  db_.prepare("DELETE FROM missions WHERE id = ?1").bind(1, missionId).run();
  if (sqlite3_changes(db_.handle()) == 0) detail::throwMissing(db_, "mission", missionId);
  scope.commit();
}

std::int64_t MissionRepository::startRun(std::int64_t missionId) {
  if (!findMission(missionId)) detail::throwMissing(db_, "mission", missionId);
  detail::WriteScope scope(db_.handle());
  db_.prepare("INSERT INTO mission_runs(mission_id) VALUES (?1)").bind(1, missionId).run();
  const auto id = sqlite3_last_insert_rowid(db_.handle());
  scope.commit();
  return id;
}

void MissionRepository::appendLog(std::int64_t runId, std::string_view line) {
  detail::WriteScope scope(db_.handle());
  db_.prepare("UPDATE mission_runs SET log = log || ?2 || char(10) WHERE id = ?1")
      .bind(1, runId)
      .bind(2, line)
      .run();
  if (sqlite3_changes(db_.handle()) == 0) detail::throwMissing(db_, "mission run", runId);
  scope.commit();
}

void MissionRepository::finishRun(std::int64_t runId, MissionOutcome outcome) {
  detail::WriteScope scope(db_.handle());
  db_.prepare("UPDATE mission_runs SET ended_at = " + std::string(kNow) +
              ", outcome = ?2 WHERE id = ?1")
      .bind(1, runId)
      .bind(2, missionOutcomeName(outcome))
      .run();
  if (sqlite3_changes(db_.handle()) == 0) detail::throwMissing(db_, "mission run", runId);
  scope.commit();
}

void MissionRepository::setRunNumbers(std::int64_t runId, const MissionRunNumbers& n) {
  detail::WriteScope scope(db_.handle());
  auto st = db_.prepare(
      "UPDATE mission_runs SET duration_s = ?2, distance_m = ?3, min_ttc_s = ?4, "
      "final_lateral_error_m = ?5, final_heading_error_deg = ?6, collisions = ?7, "
      "alignment_object = ?8, alignment_error_mm = ?9, alignment_error_deg = ?10 WHERE id = ?1");
  st.bind(1, runId);
  auto real = [&st](int i, const std::optional<double>& v) {
    if (v)
      st.bind(i, *v);
    else
      st.bindNull(i);
  };
  real(2, n.durationSeconds);
  real(3, n.distanceMetres);
  real(4, n.minTtcSeconds);
  real(5, n.finalLateralErrorMetres);
  real(6, n.finalHeadingErrorDegrees);
  if (n.collisions)
    st.bind(7, *n.collisions);
  else
    st.bindNull(7);
  if (n.alignmentObject)
    st.bind(8, std::string_view(*n.alignmentObject));
  else
    st.bindNull(8);
  real(9, n.alignmentErrorMm);
  real(10, n.alignmentErrorDeg);
  st.run();
  if (sqlite3_changes(db_.handle()) == 0) detail::throwMissing(db_, "mission run", runId);
  scope.commit();
}

std::int64_t MissionRepository::findOrCreateMission(std::int64_t mapId, std::string_view name,
                                                    std::int64_t goalNode) {
  for (const auto& m : missions(mapId))
    if (m.name == name) {
      if (m.goalNode != goalNode) setGoal(m.id, goalNode);
      return m.id;
    }
  return createMission(mapId, name, goalNode);
}

std::vector<MissionRunRecord> MissionRepository::runs(std::int64_t missionId) const {
  auto st = db_.prepare(
      "SELECT id, mission_id, started_at, ended_at, outcome, log, duration_s, distance_m, "
      "min_ttc_s, final_lateral_error_m, final_heading_error_deg, collisions, alignment_object, "
      "alignment_error_mm, alignment_error_deg FROM mission_runs "
      "WHERE mission_id = ?1 ORDER BY id");
  st.bind(1, missionId);
  std::vector<MissionRunRecord> out;
  while (st.step()) {
    MissionRunRecord r{
        st.columnInt64(0), st.columnInt64(1), st.columnText(2), {}, {}, st.columnText(5), {}};
    if (!st.columnIsNull(3)) r.endedAt = st.columnText(3);
    if (!st.columnIsNull(4)) r.outcome = missionOutcomeFromName(st.columnText(4));
    auto real = [&st](int i) -> std::optional<double> {
      if (st.columnIsNull(i)) return std::nullopt;
      return st.columnDouble(i);
    };
    r.numbers.durationSeconds = real(6);
    r.numbers.distanceMetres = real(7);
    r.numbers.minTtcSeconds = real(8);
    r.numbers.finalLateralErrorMetres = real(9);
    r.numbers.finalHeadingErrorDegrees = real(10);
    if (!st.columnIsNull(11)) r.numbers.collisions = st.columnInt64(11);
    if (!st.columnIsNull(12)) r.numbers.alignmentObject = st.columnText(12);
    r.numbers.alignmentErrorMm = real(13);
    r.numbers.alignmentErrorDeg = real(14);
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace visnav::store
