#pragma once
// Recording switched on and off while the engine runs (the GUI's Record button, docs/recording.md):
// the session wraps its devices once with recordThrough(device, switch); every call then goes to
// the device and, while a recording is on, to its Recorder. start() opens a Recorder on a new or
// empty folder with the devices' manifest; stop() detaches and closes it (drains the queue,
// writes the "end" line). Thread-safe: the engine's device workers record while the UI starts
// and stops.

#include <filesystem>
#include <memory>
#include <mutex>
#include <vector>

#include "visnav/recording/recorder.h"

namespace visnav::recording {

class RecordingSwitch {
 public:
  /// `devices` is the manifest's device part (describeDevices), `simulatedClock` and `period`
  /// describe the engine.
  RecordingSwitch(RecordingManifest devices, bool simulatedClock, hardware::Duration period);

  /// Throws RecordingError (folder not empty, cannot be created) or std::logic_error when a
  /// recording is already on. `runJson` is the manifest's "run" object.
  void start(const std::filesystem::path& folder, const std::string& runJson = "{}",
             RecorderOptions options = {});
  /// Close the current recording (no-op when off); returns its final status.
  RecorderStatus stop();
  /// The current recorder, null when off (for status() while recording).
  std::shared_ptr<Recorder> recorder() const;
  bool recording() const { return recorder() != nullptr; }

 private:
  RecordingManifest devices_;
  mutable std::mutex mutex_;
  std::shared_ptr<Recorder> recorder_;
};

/// Devices that record through the switch while it is on (null in, null out).
std::shared_ptr<hardware::MobileBase> recordThrough(std::shared_ptr<hardware::MobileBase> base,
                                                    std::shared_ptr<RecordingSwitch> s);
std::shared_ptr<hardware::PanTilt> recordThrough(std::shared_ptr<hardware::PanTilt> panTilt,
                                                 std::shared_ptr<RecordingSwitch> s);
std::shared_ptr<hardware::Camera> recordThrough(std::shared_ptr<hardware::Camera> camera,
                                                std::shared_ptr<RecordingSwitch> s);

}  // namespace visnav::recording
