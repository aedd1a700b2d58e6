#include "visnav/mission/registry_behaviour_factory.h"

#include <algorithm>

#include "visnav/navigation/layer_stacks.h"
#include "visnav/navigation/topological_graph.h"

namespace visnav::mission {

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

}  // namespace visnav::mission
