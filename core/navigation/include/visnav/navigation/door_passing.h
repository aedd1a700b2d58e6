#pragma once
// Door passing (thesis sec. 3.2, fig. 3.4) as a Behaviour: the door's posts are detected in the
// omni image (door_detector.h), tracked by a bearing-only EKF on odometry (door_ekf.h); the robot
// approaches parallel to the corridor, turns 90 deg towards the door, verifies that it is open
// (time to contact and texture in the opening), and passes centred with the posts symmetric in
// the omni view. A door that stays closed, or is never found, ends in Failed within
// `failAfter` seconds of clock time, never retried forever: the mission applies the edge's
// failure policy.
//
// Active from the first step with a target (it drives the robot while it searches); Done once the
// robot is through the door plane by `passedDistance`.

#include <memory>
#include <optional>
#include <string>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/geometry/robot_pose.h"
#include "visnav/navigation/behaviour.h"

namespace visnav::navigation {

struct DoorPassingSettings {
  /// Where the door is expected at the start of the edge, as an azimuth in the robot frame
  /// (rad, + left, 0 = straight ahead), e.g. from the taught odometry poses of the edge's nodes;
  /// nullopt: the nearest door seen.
  std::optional<double> expectedBearing;
  /// Distance to the door (m) expected at the start, when known (same source).
  std::optional<double> expectedDistance;
  /// The door centre in this session's odometry (x, z; theta unused) when known, e.g. the door
  /// node's taught pose through the mission's course frame; preferred over the two above, which
  /// assume the robot starts on the start node's taught pose.
  std::optional<geometry::RobotPose> expectedDoorAt;
  double failAfter = 60.0;      ///< s of clock time without passing -> Failed
  double passedDistance = 0.6;  ///< m beyond the door plane -> Done
  double speed = 0.25;          ///< m/s, forward speed while approaching and passing
  double turnRate = 0.5;        ///< rad/s, the largest turn rate it commands
  /// Forward speed while verifying that the door is open (m/s): the flow in the opening needs
  /// motion towards the door.
  double verifySpeed = 0.2;
  /// The robot verifies from at most this far from the door plane (m) and stops creeping
  /// `verifyStop` m before it (robot centre) when no verdict came yet.
  double verifyStart = 1.6, verifyStop = 0.55;
  double lintelHeight = 2.06;  ///< m above the floor (the door frame model of the detector)
  /// The door is a double door. False (a single door): a double-frame detection is read as
  /// the door plus an edge beside it (e.g. an open leaf), the door `singleDoorWidth` wide.
  bool doubleDoor = false;
  double singleDoorWidth = 0.95;  ///< m between the posts' centres, for that reading
  /// Bearing gate (rad) for matching a detection to the door tracked (or expected).
  double bearingGate = 0.35;
};

/// Where door passing is (for telemetry and tests).
enum class DoorPassingPhase {
  Search,    ///< no door detected yet (drives parallel, or backs off a door too close to see)
  Localise,  ///< door seen, the EKF waits for a second detection with parallax
  Approach,  ///< parallel to the door plane until the robot is in front of the door centre
  Turn,      ///< turning to face the door
  Verify,    ///< creeping towards it, ttc and texture in the opening
  Pass,      ///< through, centred
  Done,
  Failed
};
const char* doorPassingPhaseName(DoorPassingPhase p);

class DoorPassing final : public Behaviour {
 public:
  /// `omni`: the omni camera's model; `omniHeight`: its height above the floor (m).
  DoorPassing(const geometry::ParabolicOmniModel& omni, double omniHeight,
              DoorPassingSettings settings = {});
  ~DoorPassing() override;

  std::string name() const override { return "door passing"; }
  BehaviourOutput step(const BehaviourInput& input) override;
  void reset() override;

  DoorPassingPhase phase() const;
  /// The door tracked, in the odometry frame: its centre on the floor (x, z) and the heading of
  /// its normal through it (theta); nullopt while no door is tracked. Seen ahead, the normal is
  /// the line of sight the robot passes along, not the door plane's (door_frame_geometry.h).
  std::optional<geometry::RobotPose> door() const;
  /// The reason of the last step (also in its output).
  const std::string& lastReason() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace visnav::navigation
