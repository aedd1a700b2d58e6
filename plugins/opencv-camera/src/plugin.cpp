// opencv-camera plugin entry points (core/hardware/plugin_abi.h). One instance = one camera; a
// hardware profile names one instance per camera (docs/hardware.md).

#include <cstring>
#include <stdexcept>

#include "camera_settings.h"
#include "opencv_camera.h"
#include "visnav/hardware/device_provider.h"
#include "visnav/hardware/plugin_abi.h"

namespace visnav::cvcam {
namespace {

class CameraProvider final : public hardware::DeviceProvider {
 public:
  explicit CameraProvider(std::shared_ptr<hardware::Camera> camera) : camera_(std::move(camera)) {}
  std::vector<std::shared_ptr<hardware::Camera>> cameras() override { return {camera_}; }

 private:
  std::shared_ptr<hardware::Camera> camera_;
};

std::shared_ptr<hardware::Camera> openCamera(const CameraSettings& s) {
  switch (s.sourceKind) {
    case SourceKind::Device:
      return std::make_shared<LiveCamera>(s);
    case SourceKind::VideoFile:
      return std::make_shared<RecordedCamera>(s, openVideoFile(s.source, s.fps));
    case SourceKind::ImageFolder:
      return std::make_shared<RecordedCamera>(s, openImageFolder(s.source, s.fps));
  }
  throw std::logic_error("unknown source kind");
}

void writeError(char* error, std::size_t size, const std::string& msg) {
  if (!error || size == 0) return;
  std::strncpy(error, msg.c_str(), size - 1);
  error[size - 1] = '\0';
}

constexpr const char* kSchema = R"json({
  "name": {"type": "string", "default": "pantilt", "description": "device name: pantilt or omni"},
  "kind": {"type": "string", "enum": ["perspective", "omni"], "default": "perspective"},
  "source": {"type": "string", "required": true, "description": "device index (0), device path (/dev/video0), video file or image folder"},
  "calibration": {"type": "string", "description": "OpenCV YAML/XML or ROS camera_info file; required for perspective cameras"},
  "mirror": {"type": "object", "description": "omni: {size, h, min_elevation_deg, max_elevation_deg, centre: [x, y] in the width x height image (crops a size square around it)}"},
  "width": {"type": "integer", "default": 640}, "height": {"type": "integer", "default": 480},
  "fps": {"type": "number", "default": 30, "description": "live: requested rate; image folder without timestamps.txt: frame spacing"},
  "loop": {"type": "boolean", "default": false, "description": "replay: start again at the end"},
  "stale_ms": {"type": "number", "default": 500, "description": "no new image for this long is a device fault"}
})json";

}  // namespace
}  // namespace visnav::cvcam

VISNAV_PLUGIN_EXPORT const VisNavPluginManifest* visnav_plugin_manifest(void) {
  static const VisNavPluginManifest manifest{VISNAV_PLUGIN_ABI_VERSION, "opencv-camera", "0.1.0",
                                             "camera", visnav::cvcam::kSchema};
  return &manifest;
}

VISNAV_PLUGIN_EXPORT visnav::hardware::DeviceProvider* visnav_plugin_create(
    const char* settingsJson, char* error, std::size_t errorSize) {
  try {
    const auto settings = visnav::cvcam::parseCameraSettings(settingsJson ? settingsJson : "{}");
    return new visnav::cvcam::CameraProvider(visnav::cvcam::openCamera(settings));
  } catch (const std::exception& e) {
    visnav::cvcam::writeError(error, errorSize, e.what());
  } catch (...) {
    visnav::cvcam::writeError(error, errorSize, "unknown error");
  }
  return nullptr;
}

VISNAV_PLUGIN_EXPORT void visnav_plugin_destroy(visnav::hardware::DeviceProvider* provider) {
  delete provider;
}
