#pragma once
// The multi-rate schedule of visual navigation in clock time (issue 7 item 7,
// docs/navigation.md "Engine schedule"). One engine cycle runs, in this order:
//   perception.motion    omni views, rotation-purged flow, ttc grid, peripheral ttc
//                        (every `perception`; 0 = every engine cycle)
//   perception.features  pan-tilt features + matches for homing (every `features`, on a worker)
//   localization         topological localization on the newest omni frame (>= 2 Hz)
//   navigation           the BehaviourTask: the subsumption arbiter, homing inside it (>= 10 Hz)
// so the layers always see the perception frame of the same cycle. Lock-step runs are
// deterministic (the schedule runs on the simulated clock).
//
//   NavigationTaskSet set;
//   set.perception = session.perception;   // openSimSession already added its tasks
//   set.addPerceptionTasks = false;
//   set.arbiter = navigation::makeLayerStack(store::NodeType::Corridor, homing, nullptr);
//   auto task = addNavigationTasks(*session.engine, NavigationSchedule{}, set);

#include <memory>
#include <string>

#include "behaviour_task.h"
#include "localization_task.h"
#include "perception_task.h"

namespace visnav::app {

struct SimSessionOptions;

struct NavigationSchedule {
  hardware::Duration perception = std::chrono::milliseconds(100);    ///< flow + ttc
  hardware::Duration features = std::chrono::milliseconds(500);      ///< features + matches
  hardware::Duration localization = std::chrono::milliseconds(500);  ///< >= 2 Hz
  hardware::Duration behaviours = std::chrono::milliseconds(100);    ///< homing >= 10 Hz

  /// Empty when usable, else what is wrong, naming the field (e.g. behaviours slower than
  /// 10 Hz, localization slower than 2 Hz, perception slower than the behaviours).
  std::string validate() const;
  /// The session's perception periods (openSimSession registers the perception tasks).
  void applyTo(SimSessionOptions& options) const;
};

struct NavigationTaskSet {
  /// Required as "navigation" while the tasks exist; must not be null.
  std::shared_ptr<PerceptionControl> perception;
  /// False when the perception tasks are already on the engine (openSimSession adds them).
  bool addPerceptionTasks = true;
  PerceptionTaskConfig perceptionConfig;                    ///< periods are taken from the schedule
  std::shared_ptr<LocalizationTask> localization;           ///< null = no localization task
  std::shared_ptr<navigation::SubsumptionArbiter> arbiter;  ///< must not be null
  std::string sourcePrefix = "navigation";
};

/// Adds the tasks to `engine` (before Engine::start) in the order above and returns the
/// behaviour task (setArbiter at the next edge, setEnabled). Throws std::invalid_argument for a
/// schedule that does not validate() or a missing perception control / arbiter.
std::shared_ptr<BehaviourTask> addNavigationTasks(engine::Engine& engine,
                                                  const NavigationSchedule& schedule,
                                                  NavigationTaskSet set);

}  // namespace visnav::app
