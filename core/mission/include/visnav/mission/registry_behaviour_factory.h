#pragma once
// The EdgeBehaviourFactory built from named behaviour makers: the names are the edges' behaviour
// sets (route_planner.h defaultBehaviours: corridor_following, obstacle_avoidance, turn_around,
// door_passing, homing). A stack holds the edge's behaviours in the priority order of sec. 4.5 /
// fig. 3.6:
//   turn_around > obstacle_avoidance > door_passing > homing > corridor_following,
// (navigation::layerPriority, layer_stacks.h, is the one source of that order) plus "homing" on
// the target node's reference view when the target is a room or corridor node
// and the edge's set lacks it (issue 7: corridor: turn-around > obstacle avoidance > homing >
// corridor centering; door: door passing + obstacle avoidance; room: turn-around > obstacle
// avoidance > homing). The final homing stack is obstacle_avoidance > homing (final = true).
// A behaviour the registry lacks makes the stack null with a reason naming it: the executor
// treats that as an edge failure, so a build without the behaviour fails the mission clearly
// instead of driving with half a stack.

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "visnav/mission/edge_behaviour_factory.h"
#include "visnav/navigation/course_frame.h"
#include "visnav/navigation/reactive_memory.h"
#include "visnav/navigation/topological_graph.h"

namespace visnav::mission {

struct BehaviourRequest {
  std::optional<navigation::RouteLeg> leg;  ///< nullopt for the final homing
  store::NodeRecord target;                 ///< the node the layer works towards
  bool finalHoming = false;
  /// One per stack: turn_around writes it, obstacle_avoidance reads it (as makeLayerStack).
  std::shared_ptr<navigation::ReactiveMemory> memory;
  /// One per mission run, shared by its stacks: the taught courses and homing keep it.
  std::shared_ptr<navigation::CourseFrame> course;
};

using BehaviourMaker =
    std::function<std::shared_ptr<navigation::Behaviour>(const BehaviourRequest& request)>;

class RegistryBehaviourFactory : public EdgeBehaviourFactory {
 public:
  explicit RegistryBehaviourFactory(navigation::TopologicalGraph graph)
      : graph_(std::move(graph)) {}
  void add(std::string name, BehaviourMaker maker) { makers_[std::move(name)] = std::move(maker); }
  bool has(const std::string& name) const { return makers_.count(name) != 0; }
  std::vector<std::string> names() const;

  /// The layer names a leg's stack gets, highest priority first (whether or not registered).
  std::vector<std::string> layersFor(const navigation::RouteLeg& leg, store::NodeType toType) const;

  EdgeStack edgeStack(const navigation::RouteLeg& leg, store::NodeType toType) override;
  EdgeStack finalHomingStack(const store::NodeRecord& goal) override;
  void beginRun() override { course_->clear(); }

 private:
  EdgeStack build(const std::vector<std::string>& layers, BehaviourRequest request);
  navigation::TopologicalGraph graph_;
  std::map<std::string, BehaviourMaker> makers_;
  std::shared_ptr<navigation::CourseFrame> course_ = std::make_shared<navigation::CourseFrame>();
};

}  // namespace visnav::mission
