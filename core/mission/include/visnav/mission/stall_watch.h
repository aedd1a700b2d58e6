#pragma once
// A leg's stall (MissionSettings::stallSeconds, stallSpeed, stallDistance): the layer holding
// the motors commands at least stallSpeed while the odometry stays within stallDistance for
// stallSeconds. The robot is blocked (pushing a wall the flow cannot see); the executor fails
// the leg into its policy.

#include <optional>
#include <string>

#include "visnav/geometry/robot_pose.h"
#include "visnav/mission/mission_settings.h"
#include "visnav/navigation/subsumption_arbiter.h"

namespace visnav::mission {

class StallWatch {
 public:
  /// A new leg: nothing pushed yet.
  void reset() { since_.reset(); }
  /// This step's decision (null: none yet) and odometry; why the leg is stalled, or nullopt.
  std::optional<std::string> observe(const MissionSettings& s,
                                     const navigation::ArbiterDecision* decision, double time,
                                     const geometry::RobotPose& odometry);

 private:
  std::optional<double> since_;  ///< since when the motors push without the robot moving
  geometry::RobotPose from_;
};

}  // namespace visnav::mission
