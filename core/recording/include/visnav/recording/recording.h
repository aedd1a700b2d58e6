#pragma once
// A recording read back (docs/recording.md): the manifest and every index line, checked
// completely when opened — a missing or unreadable manifest, an index line that is not JSON or
// lacks a field, times that go backwards, a frame file that is not there: RecordingError naming
// the file and the line ("run/index.jsonl:57: cameras/omni/00000012.png: no such file").
// Samples are kept per stream in time order; sampleAt() finds the one for a time by binary
// search (seek by time, not by byte).

#include <filesystem>
#include <map>
#include <memory>
#include <opencv2/core/mat.hpp>

#include "visnav/recording/recording_types.h"

namespace visnav::recording {

class Recording {
 public:
  static std::shared_ptr<const Recording> open(const std::filesystem::path& folder);

  const std::filesystem::path& folder() const { return folder_; }
  const RecordingManifest& manifest() const { return manifest_; }
  const std::vector<OdometrySample>& odometry() const { return odometry_; }
  const std::vector<PanTiltSample>& panTilt() const { return panTilt_; }
  /// Frames of one camera (empty for an unknown name).
  const std::vector<FrameSample>& frames(const std::string& camera) const;
  const std::vector<TwistCommand>& twists() const { return twists_; }
  const std::vector<RatesCommand>& rates() const { return rates_; }
  const std::vector<TelemetryLine>& telemetry() const { return telemetry_; }
  std::uint64_t droppedFrames() const { return dropped_; }
  /// False when the index has no "end" line (the recorder did not close: a crash).
  bool complete() const { return complete_; }
  /// Clock time of the first and the last index line.
  hardware::Time start() const { return start_; }
  hardware::Time end() const { return end_; }
  std::size_t frameCount() const;

  /// The frame's image (BGR8 as recorded). Throws RecordingError naming the file and its index
  /// line when it cannot be decoded or has another size than the manifest's camera.
  cv::Mat loadImage(const std::string& camera, const FrameSample& frame) const;

 private:
  std::filesystem::path folder_;
  RecordingManifest manifest_;
  std::vector<OdometrySample> odometry_;
  std::vector<PanTiltSample> panTilt_;
  std::map<std::string, std::vector<FrameSample>> frames_;
  std::vector<TwistCommand> twists_;
  std::vector<RatesCommand> rates_;
  std::vector<TelemetryLine> telemetry_;
  std::uint64_t dropped_ = 0;
  bool complete_ = false;
  hardware::Time start_{0}, end_{0};
};

}  // namespace visnav::recording
