#pragma once
// The test rig of the mission executor's tests: plays the engine around one MissionExecutor
// with a ScriptedFactory (mission_doubles.h).

#include <QString>
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "mission_doubles.h"
#include "visnav/mission/mission_executor.h"

namespace visnav::mission::testing {

/// Plays the engine: steps the stack the executor handed out while it may drive, moves the
/// odometry forward at 0.3 m/s while driving, and feeds localization as the test sets it.
struct Rig {
  explicit Rig(store::MapGraph map, MissionSettings s = {})
      : factory(std::make_shared<ScriptedFactory>()),
        ex(navigation::TopologicalGraph(std::move(map)), factory, s) {}

  void at(navigation::LocalizationState state, std::int64_t a = 0, std::int64_t b = 0) {
    auto l = std::make_shared<navigation::LocalizationStatus>();
    l->state = state;
    l->node = a;
    l->edgeFrom = a;
    l->edgeTo = b;
    l->sequence = ++sequence;
    loc = l;
  }
  MissionCommand step(double dt = 0.1) {
    time += dt;
    MissionInput in;
    in.time = time;
    in.odometry = odom;
    in.localization = loc;
    in.decision = haveDecision ? &decision : nullptr;
    in.emergencyStopped = estop;
    in.minTtc = ttc;
    auto cmd = ex.step(in);
    if (cmd.stackChanged) {
      stack = cmd.stack;
      ++stackChanges;
      haveDecision = false;
    }
    drive = cmd.drive;
    if (cmd.relocalize) relocalizeRequests.push_back(*cmd.relocalize);
    if (cmd.finished) finished.push_back(*cmd.finished);
    if (drive && stack) {
      decision = stack->step({});
      haveDecision = true;
      if (sway > 0) {  // across the corridor and back, slowly on
        odom.x += (std::fmod(time, 2 * sway) < sway ? 0.3 : -0.3) * dt;
        odom.z += 0.05 * dt;
      } else {
        odom.z += decision.output.twist.v * dt;
      }
    }
    return cmd;
  }
  /// Steps until the state is `s` (at most `limit` steps); true when reached.
  bool until(MissionState s, int limit = 2000) {
    for (int i = 0; i < limit; ++i) {
      if (ex.status().state == s) return true;
      step();
    }
    return ex.status().state == s;
  }
  void progress(navigation::BehaviourProgress p) { factory->last->progress = p; }
  MissionState state() const { return ex.status().state; }
  bool logged(const QString& text) const {
    for (const auto& e : ex.status().events)
      if (QString::fromStdString(e.text).contains(text)) return true;
    return false;
  }

  std::shared_ptr<ScriptedFactory> factory;
  MissionExecutor ex;
  double time = 0.0;
  geometry::RobotPose odom;
  double sway = 0.0;  ///< > 0: the robot sways across for this many s each way
  std::shared_ptr<const navigation::LocalizationStatus> loc;
  std::uint64_t sequence = 0;
  navigation::ArbiterDecision decision;
  bool haveDecision = false;
  bool estop = false;
  std::optional<double> ttc;
  std::shared_ptr<navigation::SubsumptionArbiter> stack;
  bool drive = false;
  int stackChanges = 0;
  std::vector<RelocalizeRequest> relocalizeRequests;
  std::vector<FinishedRun> finished;
};

}  // namespace visnav::mission::testing
