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

#include <cstdint>
#include <deque>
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
  void beginRun() override {
    course_->clear();
    headings_.clear();
  }
  /// With a measured heading, the course frame is placed with the robot on the node's taught
  /// position, turned by it (the lateral offset stays unknown until a door or homing places it
  /// again); without one the first taught course places it as if the robot stood on the pose.
  void localizedAt(std::int64_t node, const geometry::RobotPose& odometry,
                   std::optional<double> headingToNode) override;
  /// A heading measured at a node within `reorientWithin` of the robot (by the frame), while the
  /// robot has not turned for a second, turns the frame about the robot: its position in the
  /// frame stays, its taught heading moves `reorientGain` of the way to the node's plus the
  /// measured one; a disagreement over `reorientMaxError` (rad) is an outlier. Odometry heading
  /// drift along a corridor otherwise shifts the next node sideways (0.9 m after 14 m, seed 1).
  std::optional<double> localizationSeen(const navigation::LocalizationStatus& status,
                                         const geometry::RobotPose& odometry, double time) override;
  double reorientWithin = 1.5;  ///< m
  double reorientGain = 0.3;
  double reorientMaxError = 0.09;  ///< rad (5 deg)
  std::optional<geometry::RobotPose> nodeSeenFrom(
      std::int64_t node, const geometry::RobotPose& odometry) const override;

 private:
  EdgeStack build(const std::vector<std::string>& layers, BehaviourRequest request);
  navigation::TopologicalGraph graph_;
  std::map<std::string, BehaviourMaker> makers_;
  std::shared_ptr<navigation::CourseFrame> course_ = std::make_shared<navigation::CourseFrame>();
  std::deque<std::pair<double, double>> headings_;  ///< (time, odometry heading), the last second
  std::uint64_t lastSequence_ = 0;
};

}  // namespace visnav::mission
