#pragma once
// Missions (go to a goal node of a map) and their runs (schema 2; run numbers schema 4).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace visnav::store {

enum class MissionOutcome { Succeeded, Failed, Aborted };

/// "succeeded", "failed", "aborted" (mission_runs.outcome).
std::string_view missionOutcomeName(MissionOutcome outcome);
MissionOutcome missionOutcomeFromName(std::string_view text);

struct MissionRecord {
  std::int64_t id = 0;
  std::int64_t mapId = 0;
  std::string name;
  std::int64_t goalNode = 0;  ///< 0 once the goal node was deleted: the mission needs a new goal
  std::string createdAt;
};

/// The numbers of a finished run (schema 4; the alignment schema 6); nullopt where nobody
/// measured them (the final errors and collisions come from ground truth, known only in
/// simulation).
struct MissionRunNumbers {
  std::optional<double> durationSeconds;
  std::optional<double> distanceMetres;  ///< odometric path length
  std::optional<double> minTtcSeconds;   ///< smallest time to contact while driving
  std::optional<double> finalLateralErrorMetres;
  std::optional<double> finalHeadingErrorDegrees;
  std::optional<std::int64_t> collisions;
  /// Mobile manipulation: the object the gripper was aligned with after arriving, and the final
  /// alignment of the camera against the object's pre-grasp view (simulator ground truth).
  std::optional<std::string> alignmentObject;
  std::optional<double> alignmentErrorMm;
  std::optional<double> alignmentErrorDeg;
  bool operator==(const MissionRunNumbers&) const = default;
};

struct MissionRunRecord {
  std::int64_t id = 0;
  std::int64_t missionId = 0;
  std::string startedAt;
  std::optional<std::string> endedAt;  ///< nullopt while running (or after a crash)
  std::optional<MissionOutcome> outcome;
  std::string log;
  MissionRunNumbers numbers;
};

}  // namespace visnav::store
