#pragma once
// The engine's perception tasks (issue 4, item 6): the PerceptionPipeline on the multi-rate
// schedule, only while PerceptionControl::needed(). Two tasks:
//   "perception.motion"   every motionPeriod: omni views, flow with rotation purge, ttc grid,
//                         peripheral ttc, pan-tilt flow (a few ms, inside the cycle);
//   "perception.features" every featurePeriod: features of the pan-tilt image and matches
//                         against the reference view. SIFT takes ~75 ms on two cores, more than
//                         a 30 Hz cycle, so the job runs on a worker thread started in one run
//                         and collected in the next (features lag one featurePeriod; collection
//                         waits, so lock-step runs stay deterministic).
// Both put the newest vision::PerceptionFrame under the task-product key "perception". A camera
// image of the wrong size or type is a sensor fault: the task posts engine::SafeStop naming the
// camera (every actuator zero until Resume) and publishes a frame carrying the error.

#include <memory>
#include <string>

#include "perception_control.h"
#include "visnav/engine/engine.h"

namespace visnav::app {

inline constexpr const char* kPerceptionProduct = "perception";

struct PerceptionTaskConfig {
  hardware::Duration motionPeriod = std::chrono::milliseconds(100);
  hardware::Duration featurePeriod = std::chrono::milliseconds(500);
  geometry::CameraIntrinsics panTiltIntrinsics;
  geometry::ParabolicOmniModel omniModel;
  std::string panTiltCamera = "pantilt", omniCamera = "omni";
};

/// Adds both tasks to `engine` (before Engine::start). The tasks post to `engine`.
void addPerceptionTasks(engine::Engine& engine, const PerceptionTaskConfig& config,
                        std::shared_ptr<PerceptionControl> control);

/// The task configuration from an engine's cameras: the first perspective camera is the
/// pan-tilt camera, the first omnidirectional one the omni camera (defaults when missing).
PerceptionTaskConfig perceptionConfigFor(const engine::DeviceSet& devices);

}  // namespace visnav::app
