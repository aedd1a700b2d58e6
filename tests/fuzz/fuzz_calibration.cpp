// libFuzzer target: calibration files. Each input is read as every calibration format VisNav
// loads: camera intrinsics (core/vision/calibration_file: OpenCV YAML/XML, ROS camera_info
// YAML) and the JSON files of core/calibration (hand-eye pose pairs, camera-to-tool
// extrinsics). Any input must give a result or that loader's error.
#include <cstdint>

#include "scratch_file.h"
#include "visnav/calibration/calibration_files.h"
#include "visnav/vision/calibration_file.h"
#include "visnav/vision/vision_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::ScratchFile file(".yaml");
  const auto& path = file.write(data, size);
  try {
    (void)visnav::vision::loadCameraCalibration(path);
  } catch (const visnav::vision::CalibrationError&) {
  }
  try {
    (void)visnav::calibration::loadPosePairs(path);
  } catch (const visnav::calibration::CalibrationFileError&) {
  }
  try {
    (void)visnav::calibration::loadExtrinsics(path);
  } catch (const visnav::calibration::CalibrationFileError&) {
  }
  return 0;
}
