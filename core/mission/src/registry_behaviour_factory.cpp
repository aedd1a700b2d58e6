#include "visnav/mission/registry_behaviour_factory.h"

#include <algorithm>
#include <cmath>

#include "visnav/geometry/planar_transform.h"
#include "visnav/navigation/layer_stacks.h"
#include "visnav/navigation/topological_graph.h"

namespace visnav::mission {

namespace {

/// A node's taught odometry pose, as the course frame takes it.
geometry::RobotPose taughtPose(const store::NodeRecord& n) {
  return {n.pose.x, n.pose.z, n.pose.theta};
}

}  // namespace

std::vector<std::string> RegistryBehaviourFactory::names() const {
  std::vector<std::string> out;
  for (const auto& [n, m] : makers_) out.push_back(n);
  return out;
}

std::vector<std::string> RegistryBehaviourFactory::layersFor(const navigation::RouteLeg& leg,
                                                             store::NodeType toType) const {
  auto layers = leg.behaviours;
  // The stack is the next node's (sec. 4.5): door passing only towards a door node (a leg that
  // leaves a door node starts in the doorway, the door is passed).
  if (toType != store::NodeType::Door)
    layers.erase(std::remove(layers.begin(), layers.end(), "door_passing"), layers.end());
  // fig. 3.6 / sec. 4.5: corridor and room stacks have turn-around on top and homing on the
  // target's view, whatever the edge's own set says.
  if (toType != store::NodeType::Door)
    for (const char* layer : {"turn_around", "homing"})
      if (std::find(layers.begin(), layers.end(), layer) == layers.end()) layers.push_back(layer);
  std::stable_sort(layers.begin(), layers.end(), [](const auto& a, const auto& b) {
    return navigation::layerPriority(a) < navigation::layerPriority(b);
  });
  layers.erase(std::unique(layers.begin(), layers.end()), layers.end());
  return layers;
}

EdgeStack RegistryBehaviourFactory::build(const std::vector<std::string>& layers,
                                          BehaviourRequest request) {
  std::string missing;
  for (const auto& l : layers)
    if (!has(l)) missing += (missing.empty() ? "" : ", ") + l;
  if (!missing.empty()) return {nullptr, "behaviour(s) not in this build: " + missing};
  auto arbiter = std::make_shared<navigation::SubsumptionArbiter>();
  request.memory = std::make_shared<navigation::ReactiveMemory>();
  for (const auto& l : layers) {
    auto b = makers_.at(l)(request);
    if (!b)
      return {nullptr,
              "behaviour " + l + " could not be made for " + graph_.describe(request.target.id)};
    arbiter->addLayer(std::move(b));
  }
  return {std::move(arbiter), {}};
}

EdgeStack RegistryBehaviourFactory::edgeStack(const navigation::RouteLeg& leg,
                                              store::NodeType toType) {
  return build(layersFor(leg, toType), {leg, graph_.node(leg.to), false, nullptr, course_});
}

EdgeStack RegistryBehaviourFactory::finalHomingStack(const store::NodeRecord& goal) {
  return build({"obstacle_avoidance", "homing"}, {std::nullopt, goal, true, nullptr, course_});
}

void RegistryBehaviourFactory::localizedAt(std::int64_t node, const geometry::RobotPose& odometry,
                                           std::optional<double> headingToNode) {
  if (!headingToNode || !graph_.contains(node)) return;
  auto taught = taughtPose(graph_.node(node));
  taught.theta = geometry::wrapAngle(taught.theta + *headingToNode);
  course_->place(taught, odometry);
}

std::optional<geometry::RobotPose> RegistryBehaviourFactory::nodeSeenFrom(
    std::int64_t node, const geometry::RobotPose& odometry) const {
  if (!course_->placed() || !graph_.contains(node)) return std::nullopt;
  return geometry::relativePose(odometry, course_->toSession(taughtPose(graph_.node(node))));
}

std::optional<double> RegistryBehaviourFactory::localizationSeen(
    const navigation::LocalizationStatus& status, const geometry::RobotPose& odometry,
    double time) {
  headings_.emplace_back(time, odometry.theta);
  while (!headings_.empty() && headings_.front().first < time - 1.0) headings_.pop_front();
  if (status.sequence == lastSequence_) return std::nullopt;
  lastSequence_ = status.sequence;
  if (!course_->placed() || status.state != navigation::LocalizationState::AtNode ||
      !status.headingToNode || !graph_.contains(status.node))
    return std::nullopt;
  double lo = 0.0, hi = 0.0;  // the heading's spread over the last second, about the newest
  for (const auto& [t, theta] : headings_) {
    const double d = geometry::wrapAngle(theta - odometry.theta);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  const auto seen = nodeSeenFrom(status.node, odometry);
  if (hi - lo > 0.02 || !seen || std::hypot(seen->x, seen->z) > reorientWithin) return std::nullopt;
  auto here = course_->toTaught(odometry);
  // Drift is slow and single measurements are noisy (corridor views of far, repeated texture
  // gave jumps of 10-38 deg): a larger disagreement is an outlier, a smaller one is taken in part.
  const double measured =
      geometry::wrapAngle(taughtPose(graph_.node(status.node)).theta + *status.headingToNode);
  const double error = geometry::wrapAngle(measured - here.theta);
  if (std::abs(error) > reorientMaxError) return std::nullopt;
  here.theta = geometry::wrapAngle(here.theta + reorientGain * error);
  course_->place(here, odometry);
  return -reorientGain * error;
}

}  // namespace visnav::mission
