#pragma once
// Recording decorators: a device that forwards every call to the real one and hands what went
// through (samples read, commands sent, with the call's clock time) to a Recorder. The engine
// calls them from its guarded device workers; recording only queues.

#include <functional>
#include <memory>
#include <vector>

#include "visnav/recording/recorder.h"

namespace visnav::recording {

/// Where a decorator's calls are recorded: the recorder, or null while not recording (called on
/// every device call, from the engine's device workers).
using RecorderSource = std::function<std::shared_ptr<Recorder>()>;

std::shared_ptr<hardware::MobileBase> recordVia(std::shared_ptr<hardware::MobileBase> base,
                                                RecorderSource source);
std::shared_ptr<hardware::PanTilt> recordVia(std::shared_ptr<hardware::PanTilt> panTilt,
                                             RecorderSource source);
std::shared_ptr<hardware::Camera> recordVia(std::shared_ptr<hardware::Camera> camera,
                                            RecorderSource source);

/// Always recording to `recorder`.
std::shared_ptr<hardware::MobileBase> recordTo(std::shared_ptr<hardware::MobileBase> base,
                                               std::shared_ptr<Recorder> recorder);
std::shared_ptr<hardware::PanTilt> recordTo(std::shared_ptr<hardware::PanTilt> panTilt,
                                            std::shared_ptr<Recorder> recorder);
std::shared_ptr<hardware::Camera> recordTo(std::shared_ptr<hardware::Camera> camera,
                                           std::shared_ptr<Recorder> recorder);

/// The manifest's device part (names, limits, camera models) for these devices; null ones are
/// left out.
RecordingManifest describeDevices(const std::shared_ptr<hardware::MobileBase>& base,
                                  const std::shared_ptr<hardware::PanTilt>& panTilt,
                                  const std::vector<std::shared_ptr<hardware::Camera>>& cameras);

}  // namespace visnav::recording
