#pragma once
// Settings of one opencv-camera instance (docs/hardware.md), parsed and checked before any
// device is opened. Every error names the setting ("settings.fps: expected a number > 0").

#include <filesystem>
#include <optional>
#include <string>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/hardware/devices.h"
#include "visnav/hardware/omni_mirror.h"

namespace visnav::cvcam {

enum class SourceKind { Device, VideoFile, ImageFolder };

struct CameraSettings {
  std::string name = "pantilt";  ///< device name: "pantilt" or "omni" by convention
  hardware::CameraKind kind = hardware::CameraKind::Perspective;
  SourceKind sourceKind = SourceKind::Device;
  std::string source;    ///< as given: "0", "/dev/video0", a video file or a folder
  int deviceIndex = -1;  ///< for "0", "1", ...
  int width = 640, height = 480;
  double fps = 30.0;       ///< live: requested; folder without timestamps: frame spacing
  bool loop = false;       ///< replay: start again at the end instead of failing
  double staleMs = 500.0;  ///< no new frame for this long is a device fault
  std::optional<std::filesystem::path> calibration;
  geometry::CameraIntrinsics intrinsics;  ///< from the calibration file (perspective)
  /// settings.mirror (omni); with mirror.centre the camera crops each width x height frame to
  /// the mirror.size square centred on it.
  hardware::OmniMirror mirror;
};

/// Parse the plugin's settings JSON text; throws std::runtime_error naming the field.
CameraSettings parseCameraSettings(const std::string& json);

}  // namespace visnav::cvcam
