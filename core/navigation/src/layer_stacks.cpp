#include "visnav/navigation/layer_stacks.h"

namespace visnav::navigation {

std::shared_ptr<SubsumptionArbiter> makeLayerStack(store::NodeType nodeType,
                                                   std::shared_ptr<Behaviour> homing,
                                                   std::shared_ptr<Behaviour> doorPassing,
                                                   const ReactiveSettings& settings) {
  auto stack = std::make_shared<SubsumptionArbiter>();
  auto memory = std::make_shared<ReactiveMemory>(settings.memory);
  auto add = [&](std::shared_ptr<Behaviour> layer) {
    if (layer) stack->addLayer(std::move(layer));
  };
  switch (nodeType) {
    case store::NodeType::Corridor:  // fig. 3.6, sec. 4.5
      add(std::make_shared<TurnAround>(settings.turnAround, memory));
      add(std::make_shared<ObstacleAvoidance>(settings.obstacleAvoidance, memory));
      add(std::move(homing));
      add(std::make_shared<CorridorCentering>(settings.corridorCentering));
      break;
    case store::NodeType::Door: {  // sec. 4.5: "the door posts represent no obstacles"
      auto oa = settings.obstacleAvoidance;
      oa.ignorePosts = true;
      add(std::make_shared<ObstacleAvoidance>(oa, nullptr));
      add(std::move(doorPassing));
      break;
    }
    case store::NodeType::Room:
      add(std::make_shared<TurnAround>(settings.turnAround, memory));
      add(std::make_shared<ObstacleAvoidance>(settings.obstacleAvoidance, memory));
      add(std::move(homing));
      break;
  }
  return stack;
}

std::string describeLayerStack(store::NodeType nodeType, const SubsumptionArbiter& stack) {
  std::string s = nodeType == store::NodeType::Corridor ? "corridor"
                  : nodeType == store::NodeType::Door   ? "door"
                                                        : "room";
  s += ":";
  for (std::size_t i = 0; i < stack.layers().size(); ++i)
    s += (i ? " > " : " ") + stack.layers()[i]->name();
  return s;
}

}  // namespace visnav::navigation
