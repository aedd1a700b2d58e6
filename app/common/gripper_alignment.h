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
#include "visnav/store/database.h"

namespace visnav::app {

struct TaughtObject {
  std::string name;
  std::int64_t objectSetId = 0;
  int views = 0;
  double rWithCriteria = 0.0;  ///< the cost model on its held-out runs
};

/// Captures every known product's views with the robot at the taught docking pose, trains its
/// cost model (bench::trainCostModel on the arm's own runs) and stores the graph as an object
/// set of `mapId` named after the product. `progress(done, total)` over the training runs.
std::vector<TaughtObject> teachWorkcellObjects(store::Database& db, std::int64_t mapId,
                                               std::uint64_t seed = 1,
                                               const std::function<void(int, int)>& progress = {});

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

/// "aligned with 'cereal box' in 78 iterations over 3 views: 0.05 mm, 0.10 deg" or the failure.
std::string gripperAlignmentLine(const nlohmann::json& alignment);

}  // namespace visnav::app
