#pragma once
// The switch and settings of the engine's perception task (perception_task.h), shared between
// the engine thread and whoever needs perception: the GUI's overlays and panel, later the
// behaviours. Perception runs only while at least one requester needs it; settings and the
// reference view apply from the task's next run. Thread-safe.

#include <cstdint>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "visnav/vision/perception_pipeline.h"

namespace visnav::app {

class PerceptionControl {
 public:
  explicit PerceptionControl(vision::PerceptionSettings settings = {});

  /// `who` ("gui", "homing", ...) needs perception (or no longer does).
  void require(const std::string& who, bool needed);
  bool needed() const;
  std::vector<std::string> requesters() const;

  /// Throws vision::VisionError naming the field when the settings do not validate().
  void setSettings(const vision::PerceptionSettings& settings);
  vision::PerceptionSettings settings() const;
  /// Increases with every setSettings.
  std::uint64_t settingsVersion() const;

  /// Match the pan-tilt features against this view from now on (null = no reference).
  void setReference(std::shared_ptr<const vision::FeatureSet> reference);
  /// The next features the task extracts become the reference view.
  void useNextFeaturesAsReference();

  struct ReferenceRequest {
    std::uint64_t version = 0;  ///< increases with every request
    bool fromNextFeatures = false;
    std::shared_ptr<const vision::FeatureSet> reference;
  };
  ReferenceRequest referenceRequest() const;

 private:
  mutable std::mutex mutex_;
  std::set<std::string> requesters_;
  vision::PerceptionSettings settings_;
  std::uint64_t settingsVersion_ = 0;
  ReferenceRequest reference_;
};

}  // namespace visnav::app
