#pragma once
// The mission step "align the gripper with object O" (issue 8 item 7, docs/mobile-manipulation.md)
// in the simulated workcell of bench/object_alignment.h: teaching stores the known products'
// reference views, view graphs and cost models with the map (one object set each, the arm at
// the docking pose); after a mission has docked, the step loads them, recognises the object on
// the table and servos the arm's camera to O's pre-grasp view. The docking error enters only as
// where the simulator puts the arm; the step sees images.

#include <cstdint>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "visnav/geometry/robot_pose.h"
#include "visnav/mission/mission_run_recorder.h"
#include "visnav/store/database.h"

namespace visnav::app {

struct TaughtObject {
  std::string name;
  std::int64_t objectSetId = 0;
  int views = 0;
  double rWithCriteria = 0.0;  ///< the cost model on its held-out runs
};

/// Captures every known product's views with the robot where it stands, trains its cost model
/// (bench::trainCostModel on the arm's own runs) and stores the graph as an object set of
/// `mapId` named after the product, with `placement` (the robot's true pose now, simulator
/// ground truth) as where the simulated workcell stands. `progress(done, total)` over the
/// training runs.
std::vector<TaughtObject> teachWorkcellObjects(store::Database& db, std::int64_t mapId,
                                               const geometry::RobotPose& placement,
                                               std::uint64_t seed = 1,
                                               const std::function<void(int, int)>& progress = {});

/// Where the robot stands against the workcell of object `object` of map `mapId`: its true pose
/// `robot` relative to the stored placement (docs/frames.md: x lateral, z forward). The input of
/// alignGripperStep. std::runtime_error naming the object when the map has no such object set
/// or it has no workcell placement (taught before schema 7, or not in simulation).
geometry::RobotPose workcellOffset(store::Database& db, std::int64_t mapId,
                                   const std::string& object, const geometry::RobotPose& robot);

/// The products of the map's workcell: its object sets with reference views, a cost model and a
/// workcell placement (what the mission console offers to align with), by name.
std::vector<std::string> workcellObjects(store::Database& db, std::int64_t mapId);

struct GripperAlignmentOptions {
  std::string object;      ///< O: an object set of the map
  std::string onTable;     ///< what the simulator puts on the table ("" = O; "none" = nothing)
  std::uint64_t seed = 1;  ///< the arm camera's noise
};

/// The step, after the robot docked at `docked` (its true pose relative to the taught docking
/// pose; the simulator places the arm with it). Returns the JSON of docs/cli.md ("alignment":
/// outcome "aligned" | "failed", reason, recognised, similarity, iterations, switches, views,
/// final_error_mm, final_error_deg). std::runtime_error naming the map's object sets when O is
/// none of them; store::StoreError when a stored set is damaged.
nlohmann::json alignGripperStep(store::Database& db, std::int64_t mapId,
                                const GripperAlignmentOptions& options,
                                const geometry::RobotPose& docked);

/// The step after mission run `runId` ended Done with the robot's true pose `robot` (simulator
/// ground truth; it only places the simulated arm): aligns with options.object from where the
/// robot stands against its workcell (workcellOffset), appends gripperAlignmentLine to the run's
/// log, stores the alignment numbers and marks the run failed when the arm did not align. When
/// the step cannot run (no such object, no placement, a damaged set) the run is marked failed
/// with the reason in its log, then the error is rethrown.
nlohmann::json alignAfterRun(mission::MissionRunRecorder& recorder, std::int64_t runId,
                             const GripperAlignmentOptions& options,
                             const geometry::RobotPose& robot);

/// "aligned with 'cereal box' in 78 iterations over 3 views: 0.05 mm, 0.10 deg" or the failure.
std::string gripperAlignmentLine(const nlohmann::json& alignment);

}  // namespace visnav::app
