#pragma once
// Where the executor gets the layer stack for an edge (sec. 4.5: the edge's behaviour set and the
// node type it leads to select the layers) and for the final homing at the goal. The real
// factory builds the behaviours of core/navigation; tests use doubles. A factory that cannot
// build a stack for a leg returns null with a reason: the executor treats it as an edge failure.

#include <memory>
#include <string>

#include "visnav/navigation/route_planner.h"
#include "visnav/navigation/subsumption_arbiter.h"
#include "visnav/store/map_records.h"

namespace visnav::mission {

struct EdgeStack {
  std::shared_ptr<navigation::SubsumptionArbiter> arbiter;  ///< null: cannot travel this edge
  std::string reason;  ///< why there is none ("no door_passing behaviour in this build")
};

class EdgeBehaviourFactory {
 public:
  virtual ~EdgeBehaviourFactory() = default;
  /// The layers for travelling `leg` towards a node of type `toType`.
  virtual EdgeStack edgeStack(const navigation::RouteLeg& leg, store::NodeType toType) = 0;
  /// The layers for the final homing on the goal node's reference view.
  virtual EdgeStack finalHomingStack(const store::NodeRecord& goal) = 0;
  /// A mission run starts: forget what the previous run's stacks shared (the course frame).
  virtual void beginRun() {}
};

}  // namespace visnav::mission
