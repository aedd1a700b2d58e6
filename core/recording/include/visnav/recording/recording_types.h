#pragma once
// What a recording holds (docs/recording.md): the manifest (format version, devices, start
// time) and the timed samples of the index. Every sample carries `t`, the engine's clock time of
// the device call that produced or received it; replay delivers a sample at that time.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "visnav/hardware/devices.h"

namespace visnav::recording {

inline constexpr int kFormatVersion = 1;
inline constexpr const char* kManifestFile = "manifest.json";
inline constexpr const char* kIndexFile = "index.jsonl";

/// A recording that cannot be written or read; the message names the file (and line).
class RecordingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CameraDescription {
  std::string name;  ///< also the folder cameras/<name>/
  hardware::CameraKind kind = hardware::CameraKind::Perspective;
  geometry::CameraIntrinsics intrinsics;
  geometry::ParabolicOmniModel omni;
};

struct RecordingManifest {
  int version = kFormatVersion;
  std::string startedUtc;  ///< ISO 8601, filled by the Recorder
  bool simulatedClock = true;
  hardware::Duration period{0};  ///< the engine's cycle period, 0 = unknown
  std::optional<std::string> baseName;
  hardware::BaseLimits baseLimits;
  std::optional<std::string> panTiltName;
  hardware::PanTiltLimits panTiltLimits;
  std::vector<CameraDescription> cameras;
  /// What was run, as JSON text (the application's, e.g. the controller and its gains).
  std::string runJson = "{}";
};

struct OdometrySample {
  hardware::Time t{0};
  hardware::Odometry odometry;
};
struct PanTiltSample {
  hardware::Time t{0};
  hardware::PanTiltState state;
};
struct FrameSample {
  hardware::Time t{0};
  hardware::Time stamp{0};
  std::uint64_t sequence = 0;
  std::string file;  ///< relative to the recording folder
  int line = 0;      ///< index line, for messages
};
struct TwistCommand {
  hardware::Time t{0};
  geometry::Twist2D twist;
};
struct RatesCommand {
  hardware::Time t{0};
  double pan = 0.0, tilt = 0.0;
};
/// One controller step: who commanded (layer / controller) and what it asked for, before the
/// engine's safety stage.
struct TelemetryLine {
  hardware::Time t{0};
  std::uint64_t cycle = 0;
  std::string source;
  geometry::Twist2D twist;
  bool drivesPanTilt = false;
  double pan = 0.0, tilt = 0.0;
};

/// Index of the newest sample with t <= time (binary search), nullopt when every one is later.
template <class Sample>
std::optional<std::size_t> sampleAt(const std::vector<Sample>& samples, hardware::Time time) {
  std::size_t lo = 0, hi = samples.size();  // first index with t > time
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (samples[mid].t <= time)
      lo = mid + 1;
    else
      hi = mid;
  }
  if (lo == 0) return std::nullopt;
  return lo - 1;
}

}  // namespace visnav::recording
