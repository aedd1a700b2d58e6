#pragma once
// Test-only stand-ins for the real behaviours (homing, door passing, ...): a layer whose output
// the test scripts, and a factory that builds one such layer per edge and counts its calls.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "visnav/mission/edge_behaviour_factory.h"
#include "visnav/navigation/behaviour.h"
#include "visnav/navigation/topological_graph.h"

namespace visnav::mission::testing {

/// Claims the motors with a forward twist (or the one the test sets) and reports whatever progress
/// the test sets.
class ScriptedBehaviour : public navigation::Behaviour {
 public:
  explicit ScriptedBehaviour(std::string name) : name_(std::move(name)) {}
  std::string name() const override { return name_; }
  navigation::BehaviourOutput step(const navigation::BehaviourInput&) override {
    ++steps;
    navigation::BehaviourOutput o;
    o.active = true;
    o.twist = twist;
    o.progress = progress;
    o.reason = reason;
    o.holdsEdge = holdsEdge;
    return o;
  }
  void reset() override { ++resets; }
  navigation::BehaviourProgress progress = navigation::BehaviourProgress::Running;
  bool holdsEdge = false;  ///< inside a manoeuvre that ends the edge itself (door passing)
  geometry::Twist2D twist{0.3, 0.0};
  std::string reason = "scripted";
  int steps = 0, resets = 0;

 private:
  std::string name_;
};

class ScriptedFactory : public EdgeBehaviourFactory {
 public:
  EdgeStack edgeStack(const navigation::RouteLeg& leg, store::NodeType) override {
    ++edgeCalls[leg.edgeId];
    if (missing.count(leg.edgeId)) return {nullptr, "no behaviour for edge in this test"};
    last = std::make_shared<ScriptedBehaviour>("edge " + std::to_string(leg.edgeId));
    return {std::make_shared<navigation::SubsumptionArbiter>(
                std::vector<std::shared_ptr<navigation::Behaviour>>{last}),
            {}};
  }
  EdgeStack finalHomingStack(const store::NodeRecord& goal) override {
    ++homingCalls;
    if (noHoming) return {nullptr, "no homing behaviour in this test"};
    last = std::make_shared<ScriptedBehaviour>("homing on " + goal.name);
    return {std::make_shared<navigation::SubsumptionArbiter>(
                std::vector<std::shared_ptr<navigation::Behaviour>>{last}),
            {}};
  }
  void localizedAt(std::int64_t node, const geometry::RobotPose&,
                   std::optional<double> heading) override {
    localized.push_back({node, heading});
  }
  std::optional<geometry::RobotPose> nodeSeenFrom(
      std::int64_t node, const geometry::RobotPose& odometry) const override {
    return seenFrom ? seenFrom(node, odometry) : std::nullopt;
  }
  /// What nodeSeenFrom answers (unset: nothing, the executor's own gate).
  std::function<std::optional<geometry::RobotPose>(std::int64_t, const geometry::RobotPose&)>
      seenFrom;
  std::map<std::int64_t, int> edgeCalls;
  std::vector<std::pair<std::int64_t, std::optional<double>>> localized;
  std::map<std::int64_t, bool> missing;
  int homingCalls = 0;
  bool noHoming = false;
  std::shared_ptr<ScriptedBehaviour> last;
};

/// Nodes 1..n on a line 2 m apart (z), edges i -> i+1 with ids 10 + i, plus `extra` edges.
inline store::MapGraph lineMap(int n, store::FailurePolicy policy = {},
                               std::vector<store::EdgeRecord> extra = {}) {
  store::MapGraph g;
  g.map = {1, "test map", "", ""};
  for (int i = 1; i <= n; ++i) {
    store::NodeRecord r;
    r.id = i;
    r.mapId = 1;
    r.type = i == n ? store::NodeType::Room : store::NodeType::Corridor;
    r.name = "n" + std::to_string(i);
    r.pose = {0.0, 2.0 * (i - 1), 0.0};
    g.nodes.push_back(r);
  }
  for (int i = 1; i < n; ++i) {
    store::EdgeRecord e;
    e.id = 10 + i;
    e.mapId = 1;
    e.fromNode = i;
    e.toNode = i + 1;
    e.type = i == 1 ? store::EdgeType::Door : store::EdgeType::Corridor;
    e.failurePolicy = policy;
    e.cost = 1.0;
    g.edges.push_back(e);
  }
  for (auto& e : extra) g.edges.push_back(e);
  return g;
}

}  // namespace visnav::mission::testing
