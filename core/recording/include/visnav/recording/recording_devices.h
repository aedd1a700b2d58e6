#pragma once
// Recording decorators: a device that forwards every call to the real one and hands what went
// through (samples read, commands sent, with the call's clock time) to a Recorder. The engine
// calls them from its guarded device workers; recording only queues.

#include <memory>
#include <vector>

#include "visnav/recording/recorder.h"

namespace visnav::recording {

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
