#pragma once
// Where the executor gets the layer stack for an edge (sec. 4.5: the edge's behaviour set and the
// node type it leads to select the layers) and for the final homing at the goal. The real
// factory builds the behaviours of core/navigation; tests use doubles. A factory that cannot
// build a stack for a leg returns null with a reason: the executor treats it as an edge failure.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "visnav/geometry/robot_pose.h"
#include "visnav/navigation/localization_status.h"
#include "visnav/navigation/route_planner.h"
#include "visnav/navigation/subsumption_arbiter.h"
#include "visnav/store/map_records.h"

namespace visnav::mission {

struct EdgeStack {
  std::shared_ptr<navigation::SubsumptionArbiter> arbiter;  ///< null: cannot travel this edge
  std::string reason;  ///< why there is none ("no door_passing behaviour in this build")
};

class EdgeBehaviourFactory {
 public:
  virtual ~EdgeBehaviourFactory() = default;
  /// The layers for travelling `leg` towards a node of type `toType`.
  virtual EdgeStack edgeStack(const navigation::RouteLeg& leg, store::NodeType toType) = 0;
  /// The layers for the final homing on the goal node's reference view.
  virtual EdgeStack finalHomingStack(const store::NodeRecord& goal) = 0;
  /// A mission run starts: forget what the previous run's stacks shared (the course frame).
  virtual void beginRun() {}
  /// The run's localization recognised `node` with the robot at `odometry`, turned by
  /// `headingToNode` (rad, + left) from the node's taught heading when it was measured
  /// (LocalizationStatus::headingToNode): the course frame is oriented there.
  virtual void localizedAt(std::int64_t node, const geometry::RobotPose& odometry,
                           std::optional<double> headingToNode) {
    (void)node, (void)odometry, (void)headingToNode;
  }
  /// Every step of a leg with the newest localization: a factory keeping a course frame turns it
  /// by a heading measured at a node nearby (LocalizationStatus::headingToNode). Returns the turn
  /// (rad) when it turned it, for the run's log.
  virtual std::optional<double> localizationSeen(const navigation::LocalizationStatus& status,
                                                 const geometry::RobotPose& odometry, double time) {
    (void)status, (void)odometry, (void)time;
    return std::nullopt;
  }
  /// `node`'s taught pose seen from the robot at `odometry` (relativePose: x left, z ahead,
  /// theta its heading against the robot's), where the factory knows it (the course frame
  /// placed); the executor's arrival gate then uses it (mission_settings.h).
  virtual std::optional<geometry::RobotPose> nodeSeenFrom(
      std::int64_t node, const geometry::RobotPose& odometry) const {
    (void)node, (void)odometry;
    return std::nullopt;
  }
};

}  // namespace visnav::mission
