#pragma once
// The engine task that runs topological localization (core/navigation) on the newest omni
// frame and publishes an immutable navigation::LocalizationStatus under the task-product key
// "localization" (telemetry readers: the map view, the status bar). core/navigation cannot
// link the engine, so this adapter lives here.
//
// The omni extraction (SIFT, ~90 ms here) and the matching run on a background thread, not in
// the engine's cycle: a step starts the job on the newest frame, collect() publishes its status
// once it is done. On the wall clock collect() never waits; in lock-step (setLockStep) it waits
// at the first cycle after the start, so a run gives the same statuses at the same simulated
// times on any machine.
//
//   auto task = std::make_shared<LocalizationTask>(std::move(localizer));
//   task->setLockStep(engine.clock().isSimulated());
//   engine.addTask("localization", 200ms, [task](const engine::CycleContext& c) { (*task)(c); });
//   engine.addTask("localization.collect", 0ns, [task](auto& c) { task->collect(c); });
//   task->requestRelocalizeAt(node);  // any thread (operator action)

#include <atomic>
#include <cstdint>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "visnav/engine/engine.h"
#include "visnav/navigation/localizer.h"
#include "visnav/navigation/place_features.h"
#include "visnav/vision/feature_extractor.h"

namespace visnav::app {

class LocalizationTask {
 public:
  static constexpr const char* kProductKey = "localization";

  explicit LocalizationTask(
      navigation::Localizer localizer,
      vision::FeatureExtractorSettings extractor = navigation::placeFeatureSettings(),
      std::string camera = "omni");

  /// One step on the engine thread: takes a finished job's status (collect), then starts a job
  /// on the camera's newest frame if it is new (or an operator request is pending). While a job
  /// still runs on the wall clock, the step does nothing.
  void operator()(const engine::CycleContext& c);
  /// Publishes the running job's status once it is done (engine thread, every cycle); in
  /// lock-step waits for it. True when a status was published.
  bool collect(const engine::CycleContext& c);
  /// Lock-step (the simulated clock): collect() waits for the job instead of polling it.
  void setLockStep(bool lockStep) { lockStep_ = lockStep; }

  /// Operator actions, from any thread; applied before the next step.
  void requestRelocalizeHere();
  void requestRelocalizeAt(std::int64_t nodeId);

  /// Steps that localized a frame (engine thread).
  std::uint64_t steps() const { return steps_.load(); }
  /// Why the last operator request was refused (e.g. an unknown node), empty otherwise.
  std::string lastError() const;

 private:
  struct Request {
    bool here = false;
    std::int64_t node = 0;
  };
  navigation::Localizer localizer_;
  vision::FeatureExtractor extractor_;
  std::string camera_;
  std::uint64_t lastSequence_ = 0;
  bool haveFrame_ = false;
  std::atomic<std::uint64_t> steps_{0};
  mutable std::mutex mutex_;
  std::optional<Request> request_;
  std::string lastError_;
  bool lockStep_ = false;
  /// Uses localizer_ and extractor_ while valid (nothing else touches them meanwhile); last, so
  /// it is destroyed (waiting for the thread) before what the job uses.
  std::future<navigation::LocalizationStatus> job_;
};

}  // namespace visnav::app
