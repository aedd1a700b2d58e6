#pragma once
// Missions and mission runs. Writes commit at once or join the caller's transaction.

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "visnav/store/mission_records.h"

namespace visnav::store {

class Database;

class MissionRepository {
 public:
  explicit MissionRepository(Database& db) : db_(db) {}

  /// The goal must be a node of the map (StoreError otherwise); names are unique per map.
  std::int64_t createMission(std::int64_t mapId, std::string_view name, std::int64_t goalNode);
  std::optional<MissionRecord> findMission(std::int64_t missionId) const;
  std::vector<MissionRecord> missions(std::int64_t mapId) const;  ///< by name
  void renameMission(std::int64_t missionId, std::string_view name);
  void setGoal(std::int64_t missionId, std::int64_t goalNode);
  void deleteMission(std::int64_t missionId);  ///< with its runs

  /// A new run, started now; returns its id.
  std::int64_t startRun(std::int64_t missionId);
  /// Append a line to the run's log.
  void appendLog(std::int64_t runId, std::string_view line);
  /// End the run now with `outcome`.
  void finishRun(std::int64_t runId, MissionOutcome outcome);
  /// Store the run's numbers (any time; nullopt fields are stored as NULL).
  void setRunNumbers(std::int64_t runId, const MissionRunNumbers& numbers);
  /// The mission named `name` on `mapId` going to `goalNode`, created when there is none.
  std::int64_t findOrCreateMission(std::int64_t mapId, std::string_view name,
                                   std::int64_t goalNode);
  std::vector<MissionRunRecord> runs(std::int64_t missionId) const;  ///< oldest first

 private:
  Database& db_;
};

}  // namespace visnav::store
