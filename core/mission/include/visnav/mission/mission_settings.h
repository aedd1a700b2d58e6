#pragma once
// Limits of the mission executor. Every wait is bounded: a mission never retries forever.

namespace visnav::mission {

struct MissionSettings {
  double localizeTimeout = 10.0;       ///< s in Localizing before the robot counts as lost
  double lostGrace = 1.0;              ///< s of continuous LOST while driving before stopping
  int relocalizationAttempts = 3;      ///< "relocalize here" requests before asking the operator
  double relocalizationTimeout = 5.0;  ///< s each attempt may take
  double edgeTimeout = 60.0;           ///< s an edge may take before it counts as failed
  double finalHomingTimeout = 60.0;    ///< s for the final homing
  int maxReplans = 3;                  ///< replans per goal (failure policy "replan")
  /// An edge is complete when its stack reports Done, or (when true) when localization
  /// recognises the edge's target node, or the robot on the next leg's edge (not while the
  /// layer holding the motors holds the edge: door passing inside the doorway, behaviour.h).
  bool arriveOnLocalization = true;
  /// ... but only once the odometry has moved this share of the edge's taught length (the
  /// distance between its nodes' taught poses) in a straight line from where the leg began. Omni
  /// views along a corridor look alike, and without the gate a corridor node 9 m ahead was
  /// recognised 0.5 m into its edge (docs/missions.md); 0 = no gate.
  double arriveMinProgress = 0.6;
  /// Where the factory knows where the target's taught pose is (the course frame placed,
  /// EdgeBehaviourFactory::nodeSeenFrom), that replaces the gate above: a recognition is taken
  /// within max(arriveNearMetres, arriveNearShare x the taught length) of it and with the robot
  /// within arriveNearHeading (rad) of its taught heading. The straight-line gate let "corridor
  /// z 16" end its 7 m edge 2.6 m early, before the turn to its door; without the heading, edge
  /// "door 0 -> corridor z 2" ended facing the corridor's wall, where corridor centering drove on.
  double arriveNearMetres = 0.5;
  double arriveNearShare = 0.15;
  double arriveNearHeading = 0.5;
  /// ... or once the layers have held the robot still this long (s; the taught course at its
  /// end waiting for the view, e.g. after door passing started the leg beyond its node). The
  /// gate guards against alike views passing by; standing still, none pass. 0 = never.
  double arriveStillSeconds = 2.0;
  double nominalSpeed = 0.3;  ///< m/s for the ETA

  // Odometry faults (docs/safety.md): the pose estimate cannot be trusted, so the robot stops
  // and relocalizes (Lost). Checked between consecutive steps; 0 = not checked.
  double odometryJumpMetres = 0.5;    ///< more than this between two samples is a jump
  double odometryJumpRadians = 1.0;   ///< heading change between two samples (wrapped)
  double odometryStaleSeconds = 1.0;  ///< odometry stamp not advancing for this long

  // A stall: the layer holding the motors commands at least stallSpeed forward or back for
  // stallSeconds while the odometry stays within stallDistance: the robot is blocked (pushing a
  // wall the flow cannot see). The edge fails into its policy. stallSeconds 0 = not checked.
  double stallSeconds = 3.0;
  double stallSpeed = 0.05;     ///< m/s
  double stallDistance = 0.02;  ///< m
};

}  // namespace visnav::mission
