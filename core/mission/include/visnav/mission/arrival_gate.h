#pragma once
// When localization may end a leg (MissionSettings::arriveOnLocalization and the gate settings
// below it). Omni views along a corridor look alike, so a recognition of the target is taken
// only near it: within max(arriveNearMetres, arriveNearShare x the taught length) of the target's
// taught pose and on its heading, where the factory knows that pose (the course frame), else
// after arriveMinProgress of the taught length in a straight line from where the leg began. A
// robot its layers have held still for arriveStillSeconds takes it anyway (no alike views pass
// by a robot standing still). A layer that holds its edge (door passing in the doorway,
// BehaviourOutput::holdsEdge) keeps it whatever localization says.

#include <optional>
#include <string>

#include "visnav/geometry/robot_pose.h"
#include "visnav/mission/mission_settings.h"
#include "visnav/navigation/subsumption_arbiter.h"

namespace visnav::mission {

class ArrivalGate {
 public:
  struct Verdict {
    bool take = false;
    std::string how;   ///< when taken: what to add to the recognition ("", ", the robot waiting")
    std::string note;  ///< when not taken the first time on this leg: why (for the run's log)
  };

  /// A new leg, `length` m taught, begun at `odometry`.
  void reset(const geometry::RobotPose& odometry, double length);
  /// Every step of the leg: this step's decision (null: none yet) and odometry.
  void observe(const MissionSettings& s, const navigation::ArbiterDecision* decision, double time);
  /// Localization recognises the target (or the robot on the next leg's edge); `node`: the
  /// target's taught pose seen from the robot, where known (EdgeBehaviourFactory::nodeSeenFrom).
  Verdict recognised(const MissionSettings& s, const navigation::ArbiterDecision* decision,
                     double time, const geometry::RobotPose& odometry,
                     const std::optional<geometry::RobotPose>& node);

 private:
  geometry::RobotPose start_;
  double length_ = 0.0;
  std::optional<double> stillSince_;  ///< since when the layers hold the robot still
  bool noted_ = false;                ///< "not taken" said on this leg
};

}  // namespace visnav::mission
