// libFuzzer target: camera calibration files (core/vision/calibration_file): OpenCV YAML/XML and
// ROS camera_info YAML. Any input must give a calibration or a CalibrationError.
#include <cstdint>

#include "scratch_file.h"
#include "visnav/vision/calibration_file.h"
#include "visnav/vision/vision_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::ScratchFile file(".yaml");
  try {
    const auto c = visnav::vision::loadCameraCalibration(file.write(data, size));
    (void)c;
  } catch (const visnav::vision::CalibrationError&) {
  }
  return 0;
}
