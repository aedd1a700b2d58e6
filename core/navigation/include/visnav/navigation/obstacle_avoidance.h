#pragma once
// Obstacle avoidance on the confidence-rated time-to-contact grid of the omni frontal view
// (thesis sec. 3.3.2-3.3.3, eq. 3.2-3.6, fig. 3.7). The intermediate layer: it claims the
// motors when the time to contact in the robot's path falls short of a threshold, turns toward
// the column chosen by eq. 3.6 (fixed: argmax ttc_avg conf_avg - k_s |Theta_j|, after the
// left/right choice of sec. 3.3.3, docs/thesis-errata.md) and drives at a translational
// velocity proportional to the time to contact. It releases after the path has been clear
// (ttc above the release threshold, or no confident cell ahead) for `holdCycles` frames.
//
// It turns away from the nearest obstacle in the path: only columns on the other side of the
// path column with the smallest ttc when the layer engaged are candidates (the side is held
// until the layer releases). The turn penalty of eq. 3.6 is measured
// against the course: the odometry heading low-pass filtered (courseTimeConstant) while the
// layer is passive and held while it acts (docs/thesis-errata.md). Measured against the current
// heading, as printed, every step may add another turn toward a side whose confident ttc beats the
// uncertain far corridor, and the robot ratchets into a side wall; against the travel
// direction it circumnavigates the obstacle and comes back to its course. Directions more than
// `maxDeviationDeg` from the travel direction are not chosen.
//
// Side walls and remembered textureless planes (ReactiveMemory, written by the turn-around
// layer) are kept out of the heading choice. For the door node (sec. 4.5) `ignorePosts` looks
// only at the columns of the door opening, so the posts are no obstacle.

#include <cstdint>
#include <memory>

#include "visnav/navigation/behaviour.h"
#include "visnav/navigation/reactive_memory.h"

namespace visnav::navigation {

struct ObstacleAvoidanceSettings {
  double triggerTtc = 4.0;         ///< s: activates when the path's ttc falls below this
  double releaseTtc = 6.0;         ///< s: the path counts as clear above this
  int holdCycles = 4;              ///< frames the path must stay clear before releasing
  double minConfidence = 0.2;      ///< cell confidence that counts as a measurement
  int minCellsPerColumn = 2;       ///< confident cells a path column needs to give a ttc
  double pathHalfAngleDeg = 20.0;  ///< columns within this of the heading form the path
  /// v = cruiseSpeed * ttc / triggerTtc (proportional to ttc), within [minSpeed, cruiseSpeed];
  /// minSpeed keeps enough translation for the flow.
  double cruiseSpeed = 0.3, minSpeed = 0.08;
  /// Below this path ttc the robot does not translate, it only turns (or stops without a
  /// usable column).
  double stopTtc = 1.0;
  double turnGain = 1.5;            ///< omega = turnGain * Theta (rad/s per rad)
  double maxTurnRate = 0.7;         ///< rad/s
  double turnWeight = 4.0;          ///< k_s of eq. 3.6 fixed, s/rad
  double maxDeviationDeg = 50.0;    ///< from the course
  double courseTimeConstant = 4.0;  ///< s, low-pass of the odometry heading = the course
  /// Negative control only: measure the eq. 3.6 turn against the current heading.
  bool penaliseFromCurrentHeading = false;
  /// Door node: only columns within postFreeHalfAngleDeg count (activation and heading).
  bool ignorePosts = false;
  double postFreeHalfAngleDeg = 12.0;
  /// Negative control only: choose among the columns on the obstacle's side (turn toward it).
  bool mirrorHeading = false;
};

class ObstacleAvoidance final : public Behaviour {
 public:
  /// `memory` may be null (no side-wall / textureless-plane memory).
  explicit ObstacleAvoidance(ObstacleAvoidanceSettings settings = {},
                             std::shared_ptr<const ReactiveMemory> memory = nullptr);
  std::string name() const override;
  BehaviourOutput step(const BehaviourInput& input) override;
  void reset() override;

  const ObstacleAvoidanceSettings& settings() const { return settings_; }
  /// The path's ttc of the newest frame (0 = no confident measurement ahead).
  double pathTtc() const { return pathTtc_; }

 private:
  ObstacleAvoidanceSettings settings_;
  std::shared_ptr<const ReactiveMemory> memory_;
  std::uint64_t lastFrame_ = 0;
  bool engaged_ = false;
  double travelYaw_ = 0.0;  ///< the course (filtered odometry heading)
  double lastTime_ = -1.0;
  double avoidSide_ = 0.0;  ///< + = obstacle on the left (turn right), 0 = not engaged
  int clearFor_ = 0;
  double pathTtc_ = 0.0;
  BehaviourOutput last_;
};

}  // namespace visnav::navigation
