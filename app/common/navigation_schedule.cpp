#include "navigation_schedule.h"

#include <stdexcept>

#include "session.h"

namespace visnav::app {

using namespace std::chrono_literals;

std::string NavigationSchedule::validate() const {
  auto ms = [](hardware::Duration d) {
    return std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(d).count()) + " ms";
  };
  if (perception < 0ns || features < 0ns || localization < 0ns || behaviours < 0ns)
    return "navigation schedule: a period is negative";
  if (behaviours > 100ms)
    return "navigation schedule: 'behaviours' is " + ms(behaviours) +
           ", homing needs at least 10 Hz (<= 100 ms)";
  if (localization > 500ms)
    return "navigation schedule: 'localization' is " + ms(localization) +
           ", it needs at least 2 Hz (<= 500 ms)";
  if (perception > behaviours)
    return "navigation schedule: 'perception' (" + ms(perception) +
           ") is slower than 'behaviours' (" + ms(behaviours) +
           "): the layers would act on stale flow";
  return {};
}

void NavigationSchedule::applyTo(SimSessionOptions& options) const {
  options.perceptionPeriod = perception;
  options.featurePeriod = features;
}

std::shared_ptr<BehaviourTask> addNavigationTasks(engine::Engine& engine,
                                                  const NavigationSchedule& schedule,
                                                  NavigationTaskSet set) {
  if (const auto e = schedule.validate(); !e.empty()) throw std::invalid_argument(e);
  if (!set.perception)
    throw std::invalid_argument("addNavigationTasks: no perception control given");
  if (!set.arbiter) throw std::invalid_argument("addNavigationTasks: no layer stack given");
  if (set.addPerceptionTasks) {
    auto config = set.perceptionConfig;
    config.motionPeriod = schedule.perception;
    config.featurePeriod = schedule.features;
    addPerceptionTasks(engine, config, set.perception);
  }
  set.perception->require("navigation", true);
  if (set.localization) {
    set.localization->setLockStep(engine.clock().isSimulated());
    engine.addTask("localization", schedule.localization,
                   [task = set.localization](const engine::CycleContext& c) { (*task)(c); });
    engine.addTask(
        "localization.collect", hardware::Duration(0),
        [task = set.localization](const engine::CycleContext& c) { task->collect(c); },
        engine::TaskKind::LockStepWait);
  }
  auto behaviour =
      std::make_shared<BehaviourTask>(engine, std::move(set.arbiter), std::move(set.sourcePrefix));
  engine.addTask("navigation", schedule.behaviours,
                 [behaviour](const engine::CycleContext& c) { (*behaviour)(c); });
  return behaviour;
}

}  // namespace visnav::app
