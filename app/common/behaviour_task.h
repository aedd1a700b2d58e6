#pragma once
// The engine task that runs a navigation::SubsumptionArbiter (core/navigation cannot link the
// engine, so this adapter lives here): each run builds a BehaviourInput from the cycle's sensor
// data (odometry, pan-tilt joints, the newest "perception" frame), steps the arbiter, posts the
// winner's command as engine::AutonomousMotion (source "<prefix>: <layer>"), and publishes the
// decision under the task-product key "navigation" for the mission console's subsumption view.
// A layer's non-finite command becomes engine::SafeStop naming the layer.
//
//   auto task = std::make_shared<BehaviourTask>(engine, arbiter);
//   engine.addTask("navigation", 100ms, [task](const engine::CycleContext& c) { (*task)(c); });
//   task->setEnabled(false);  // any thread: stop posting (the base stops after the dead-man)

#include <atomic>
#include <memory>
#include <mutex>
#include <string>

#include "visnav/engine/engine.h"
#include "visnav/navigation/subsumption_arbiter.h"

namespace visnav::app {

inline constexpr const char* kNavigationProduct = "navigation";

/// What the task publishes each run.
struct NavigationDecision {
  double time = 0.0;
  navigation::ArbiterDecision decision;
  bool enabled = true;
};

class BehaviourTask {
 public:
  BehaviourTask(engine::Engine& engine, std::shared_ptr<navigation::SubsumptionArbiter> arbiter,
                std::string sourcePrefix = "navigation");

  /// One step on the engine thread.
  void operator()(const engine::CycleContext& c);

  /// Replace the layer stack (e.g. at the next edge of a mission); from any thread, taken at
  /// the next step. The new arbiter is reset() first.
  void setArbiter(std::shared_ptr<navigation::SubsumptionArbiter> arbiter);
  /// Disabled, the task steps nothing and posts nothing (the dead-man stops the base).
  void setEnabled(bool enabled) { enabled_.store(enabled); }
  bool enabled() const { return enabled_.load(); }

 private:
  engine::Engine& engine_;
  std::string prefix_;
  std::atomic<bool> enabled_{true};
  std::mutex mutex_;
  std::shared_ptr<navigation::SubsumptionArbiter> pending_;
  std::shared_ptr<navigation::SubsumptionArbiter> arbiter_;
};

/// The arbiter's input from one engine cycle (sensor data only).
navigation::BehaviourInput behaviourInput(const engine::CycleContext& c);

}  // namespace visnav::app
