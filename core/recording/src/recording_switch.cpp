#include "visnav/recording/recording_switch.h"

#include <stdexcept>

#include "visnav/recording/recording_devices.h"

namespace visnav::recording {

RecordingSwitch::RecordingSwitch(RecordingManifest devices, bool simulatedClock,
                                 hardware::Duration period)
    : devices_(std::move(devices)) {
  devices_.simulatedClock = simulatedClock;
  devices_.period = period;
}

void RecordingSwitch::start(const std::filesystem::path& folder, const std::string& runJson,
                            RecorderOptions options) {
  std::lock_guard lock(mutex_);
  if (recorder_) throw std::logic_error("a recording is already running");
  auto manifest = devices_;
  manifest.runJson = runJson;
  recorder_ = std::make_shared<Recorder>(folder, manifest, options);  // refuses a non-empty one
}

RecorderStatus RecordingSwitch::stop() {
  std::shared_ptr<Recorder> r;
  {
    std::lock_guard lock(mutex_);
    r = std::move(recorder_);
  }
  if (!r) return {};
  r->close();  // a device call that took the recorder just before is ignored after close
  return r->status();
}

std::shared_ptr<Recorder> RecordingSwitch::recorder() const {
  std::lock_guard lock(mutex_);
  return recorder_;
}

namespace {

RecorderSource through(std::shared_ptr<RecordingSwitch> s) {
  return [s = std::move(s)] { return s->recorder(); };
}

}  // namespace

std::shared_ptr<hardware::MobileBase> recordThrough(std::shared_ptr<hardware::MobileBase> base,
                                                    std::shared_ptr<RecordingSwitch> s) {
  return recordVia(std::move(base), through(std::move(s)));
}
std::shared_ptr<hardware::PanTilt> recordThrough(std::shared_ptr<hardware::PanTilt> panTilt,
                                                 std::shared_ptr<RecordingSwitch> s) {
  return recordVia(std::move(panTilt), through(std::move(s)));
}
std::shared_ptr<hardware::Camera> recordThrough(std::shared_ptr<hardware::Camera> camera,
                                                std::shared_ptr<RecordingSwitch> s) {
  return recordVia(std::move(camera), through(std::move(s)));
}

}  // namespace visnav::recording
