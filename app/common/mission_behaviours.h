#pragma once
// The behaviours of core/navigation registered with a mission's RegistryBehaviourFactory
// (docs/missions.md "How legs get their stacks"): one BehaviourRegistration per session and map,
// used by `visnav-cli mission` (mission_demo.h) and the GUI's Mission dock (mission_host.h).
//   corridor_following -> CorridorCentering
//   obstacle_avoidance -> ObstacleAvoidance (ignorePosts when the target is a door node)
//   turn_around        -> TurnAround (sharing the stack's ReactiveMemory with the avoidance)
//   homing             -> HomingLayer(VisualHoming) on the target node's taught pan-tilt view
//                         (its features, pan/tilt at capture, the omni view for the switch),
//                         handing that view to PerceptionControl::setReference; on a corridor
//                         edge it engages once the view is matched, corridor centering drives
//                         until then. The final homing at a node whose taught pan-tilt image
//                         shows the docking template: DockingBehaviour (controller (a)).
//   door_passing       -> DoorPassing towards a door node, expecting the door where the taught
//                         odometry poses of the edge's nodes put it (bearing, distance)

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "mission_demo.h"
#include "perception_control.h"
#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/navigation/docking_template.h"
#include "visnav/navigation/homing_controller.h"
#include "visnav/navigation/layer_stacks.h"

namespace visnav::app {

struct MissionBehaviourContext {
  std::filesystem::path database;  ///< the map's database (reference views)
  std::int64_t mapId = 0;
  geometry::CameraIntrinsics panTilt;    ///< the pan-tilt camera of the session's robot
  geometry::ParabolicOmniModel omni;     ///< the omni camera (door passing)
  double omniHeight = 1.4;               ///< m above the floor
  double minTilt = -0.5, maxTilt = 1.3;  ///< the head's limits, rad
  /// Reference views go here (must not be null when homing is registered).
  std::shared_ptr<PerceptionControl> perception;
  /// The docking station's marker template (from the world description); none = no docking.
  std::optional<navigation::DockingTemplate> dockingTemplate;
  navigation::HomingController homingController = navigation::HomingController::Moments;
  bool homingCompensateAge = true;  ///< VisualHomingSettings::compensateAge
  navigation::ReactiveSettings reactive;
  /// Matched features of the target's view at which homing takes over on a leg (not the final
  /// homing).
  int engageMatches = 15;
  /// m before a node that sees the docking template where the taught course into it ends and
  /// the final docking starts (the docking controller's basin: bench docking_final).
  double dockingStandoff = 1.0;
  /// A node docks (its final homing is controller (a) on the template, and the course into it
  /// stops short) only when its taught pan-tilt view has the template at most this far ahead
  /// (templateDepth). "corridor z 16" sees the station through door 4 from 5 m: docking from
  /// there fails, and the 1 m standoff put the course's end against the corridor wall.
  double maxDockingDepth = 2.5;
  /// On a leg into a docking node, obstacle avoidance yields within dockingStandoff + this of
  /// the node: the station ahead is the goal.
  double dockingAvoidanceMargin = 0.6;
  /// The zones around a leg's target node (node_zone_gate.h), max(metres, nodeZoneShare x the
  /// leg's taught length): homing acts only inside homingZone (MissionSettings::arriveNear*, where
  /// localization may end the leg); corridor centering and turn-around yield inside yieldZone.
  double homingZoneMetres = 0.5, yieldZoneMetres = 1.0, nodeZoneShare = 0.15;
  /// ... and the share of the view's features that must be matched (HomingLayerSettings). Measured
  /// on the demo's corridor leg (seed 1): 2-4 % of the 857 features of "corridor z 9" match from
  /// 7-5 m, 14 % from 2 m; homing that took over at 2 % drove the robot backwards.
  double engageFraction = 0.25;
  /// Behaviour names not to register (negative controls: a stack without them fails by name).
  std::set<std::string> leaveOut;
};

/// The context for a session on `world` (empty = the default world): the pan-tilt intrinsics
/// and head limits of its robot, the docking template of its first docking station.
/// Throws what sim::loadWorld throws.
MissionBehaviourContext missionBehaviourContext(const std::filesystem::path& world,
                                                const std::filesystem::path& database,
                                                std::int64_t mapId,
                                                std::shared_ptr<PerceptionControl> perception);

/// The registration. Loads the map's views once (StoreError); a node without a pan-tilt view
/// makes its homing layer refuse ("could not be made").
BehaviourRegistration missionBehaviours(const MissionBehaviourContext& context);

}  // namespace visnav::app
