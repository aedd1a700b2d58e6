#pragma once
// The mission executor (sec. 3.1, 4.5): an explicit state machine
//   Localizing -> Planning -> Traversing(edge i of n, the edge's behaviour set) -> FinalHoming
//   -> Done
// with Paused, Aborted, EStopped, Lost (stop, bounded relocalization, then AwaitingOperator)
// and Failed (the edge's store::FailurePolicy gave up). It moves nothing itself: each step takes
// what localization, the running layer stack and odometry reported, and returns which layer
// stack should run, whether it may drive, and whether localization should be asked to
// relocalize. Plain C++ without engine or clock: app/common/mission_task.h runs it in the engine
// and tests drive it with scripted inputs. docs/missions.md has the transition table.
//
//   MissionExecutor ex(graph, factory);
//   ex.launch({goalNode});
//   every cycle: auto cmd = ex.step(input); apply cmd.stack / cmd.drive / cmd.relocalize

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "visnav/geometry/robot_pose.h"
#include "visnav/mission/arrival_gate.h"
#include "visnav/mission/edge_behaviour_factory.h"
#include "visnav/mission/mission_settings.h"
#include "visnav/mission/mission_status.h"
#include "visnav/mission/stall_watch.h"
#include "visnav/navigation/localization_status.h"
#include "visnav/navigation/route_planner.h"
#include "visnav/navigation/subsumption_arbiter.h"
#include "visnav/navigation/topological_graph.h"

namespace visnav::mission {

struct MissionInput {
  double time = 0.0;  ///< s, clock time
  geometry::RobotPose odometry;
  /// Newest localization result (null before the first one).
  std::shared_ptr<const navigation::LocalizationStatus> localization;
  /// Newest decision of the stack this executor handed out (null while none is known yet).
  const navigation::ArbiterDecision* decision = nullptr;
  bool emergencyStopped = false;  ///< the engine's e-stop (operator) is latched
  std::optional<double> minTtc;   ///< smallest time to contact of this cycle's perception, s
  /// Why the engine's safe stop (a fault) is latched; empty while none is. A driving mission
  /// pauses on it and resumes only when it is cleared and the operator confirms.
  std::string safeStop;
  /// Stamp of the odometry sample, s (nullopt: not known, staleness not checked).
  std::optional<double> odometryStamp;
};

struct RelocalizeRequest {
  std::int64_t node = 0;  ///< 0: relocalize here (global), else at this node
};

/// A run that ended in this step: what MissionRunRecorder stores.
struct FinishedRun {
  std::int64_t goal = 0;
  MissionState state = MissionState::Done;  ///< Done, Aborted or Failed
  RunNumbers numbers;
  std::string reason;
  std::vector<MissionEvent> events;
  double startTime = 0.0;
};

struct MissionCommand {
  bool stackChanged = false;
  std::shared_ptr<navigation::SubsumptionArbiter> stack;  ///< when stackChanged; null = none
  bool drive = false;  ///< the stack may post motion (false: the base stops)
  std::optional<RelocalizeRequest> relocalize;
  std::vector<MissionEvent> newEvents;
  std::optional<FinishedRun> finished;
  bool runStarted = false;  ///< a run (for status().goal) began in this step
};

class MissionExecutor {
 public:
  MissionExecutor(navigation::TopologicalGraph graph, std::shared_ptr<EdgeBehaviourFactory> factory,
                  MissionSettings settings = {});

  // Operator commands; they take effect at the next step(). NavigationError for an unknown goal.
  void launch(std::vector<std::int64_t> goals);  ///< replaces any queue; starts at Localizing
  void enqueue(std::int64_t goal);               ///< after the current goal (launches if idle)
  void pause();
  void resume();  ///< from Paused, or from EStopped once the e-stop is released
  void abort(std::string why = "operator abort");
  /// The operator's "relocalize here" (node 0: forget the last node, localize globally) or
  /// "relocalize at node N" (continue from N). From AwaitingOperator or Lost the mission then
  /// continues (Localizing); in any other state only the localization is told, and the event
  /// log says so.
  void relocalize(std::int64_t node = 0);
  /// A fault found outside the executor (e.g. runs cannot be stored): logged as a fault event,
  /// and a running mission pauses with it as the reason (resume as after an operator pause).
  void reportFault(std::string why);

  MissionCommand step(const MissionInput& input);
  const MissionStatus& status() const { return status_; }
  const navigation::TopologicalGraph& graph() const { return graph_; }
  const MissionSettings& settings() const { return settings_; }

 private:
  struct Pending {
    enum class Kind { Launch, Enqueue, Pause, Resume, Abort, Relocalize, Fault } kind;
    std::vector<std::int64_t> goals = {};
    std::string why = {};
    std::int64_t node = 0;
  };
  void applyCommands(const MissionInput& in, MissionCommand& out);
  void enter(MissionState next, const MissionInput& in, MissionCommand& out, std::string reason,
             EventLevel level = EventLevel::Info);
  void event(const MissionInput& in, MissionCommand& out, EventLevel level, std::string text);
  void startRun(const MissionInput& in, MissionCommand& out, bool fromGoalOfLastRun);
  void finishRun(const MissionInput& in, MissionCommand& out);
  void setStack(std::shared_ptr<navigation::SubsumptionArbiter> stack, MissionCommand& out);
  void plan(std::int64_t from, const MissionInput& in, MissionCommand& out);
  void startLeg(int leg, const MissionInput& in, MissionCommand& out);
  void startFinalHoming(const MissionInput& in, MissionCommand& out);
  void legFailed(const MissionInput& in, MissionCommand& out, const std::string& why);
  void replan(const MissionInput& in, MissionCommand& out, const std::string& why);
  void stepLocalizing(const MissionInput& in, MissionCommand& out);
  void stepTraversing(const MissionInput& in, MissionCommand& out);
  void stepFinalHoming(const MissionInput& in, MissionCommand& out);
  void stepLost(const MissionInput& in, MissionCommand& out);
  /// Pause a running mission for `why` (operator pause or a fault).
  void pauseFor(const MissionInput& in, MissionCommand& out, std::string why, EventLevel level);
  /// A jump or stale odometry between this and the previous step, or nullopt.
  std::optional<std::string> odometryFault(const MissionInput& in);
  /// Faults of this step: odometry -> stop and relocalize (Lost); engine safe stop -> Paused.
  void checkFaults(const MissionInput& in, MissionCommand& out);
  bool lostTooLong(const MissionInput& in);
  void updateProgress(const MissionInput& in);
  std::string legName(int leg) const;
  double legLength(const navigation::RouteLeg& leg) const;
  std::optional<std::int64_t> recognisedNode(const navigation::LocalizationStatus& s) const;

  navigation::TopologicalGraph graph_;
  std::shared_ptr<EdgeBehaviourFactory> factory_;
  MissionSettings settings_;
  MissionStatus status_;
  std::vector<Pending> pending_;

  std::optional<navigation::Route> route_;
  std::vector<std::int64_t> excludedEdges_;  ///< failed edges left out of replanning
  std::shared_ptr<navigation::SubsumptionArbiter> stack_;
  double runStart_ = 0.0;
  double stateStart_ = 0.0;  ///< when the current state (or leg, or attempt) began, pause-shifted
  double pausedAt_ = 0.0;
  double startBeforePause_ = 0.0;
  std::optional<double> lostSince_;
  StallWatch stall_;
  ArrivalGate arrival_;
  std::optional<double> waitUntil_;  ///< failure policy "wait": stopped until then
  bool waitedThisLeg_ = false;
  std::uint64_t relocalizeSequence_ = 0;  ///< localization sequence when the request was made
  std::optional<geometry::RobotPose> lastOdometry_;
  std::optional<double> lastStamp_;           ///< odometry stamp of the previous step
  double stampAdvancedAt_ = 0.0;              ///< clock time the odometry stamp last advanced
  bool staleReported_ = false;                ///< the current stale episode has been handled
  bool odometryJumped_ = false;               ///< this step's odometry sample jumped
  bool staleNow_ = false;                     ///< this step found the odometry stale
  std::optional<std::string> odometryFault_;  ///< this step's odometry fault
  double legStartDistance_ = 0.0;
  std::int64_t lastGoalReached_ = 0;
};

}  // namespace visnav::mission
