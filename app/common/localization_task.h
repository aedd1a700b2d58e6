#pragma once
// The engine task that runs topological localization (core/navigation) on the newest omni
// frame and publishes an immutable navigation::LocalizationStatus under the task-product key
// "localization" (telemetry readers: the map view, the status bar). core/navigation cannot
// link the engine, so this adapter lives here.
//
//   auto task = std::make_shared<LocalizationTask>(std::move(localizer));
//   engine.addTask("localization", 200ms, [task](const engine::CycleContext& c) { (*task)(c); });
//   task->requestRelocalizeAt(node);  // any thread (operator action)

#include <atomic>
#include <cstdint>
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

  /// One step on the engine thread: localize the camera's newest frame if it is new.
  void operator()(const engine::CycleContext& c);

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
};

}  // namespace visnav::app
