#pragma once
// Camera calibration files users already have:
//  - OpenCV's calibration output (samples/cpp/calibration.cpp, cv::FileStorage), YAML or XML:
//    image_width, image_height, camera_matrix (3x3 opencv-matrix), distortion_coefficients
//    (4, 5, 8, 12 or 14 coefficients; only k1 k2 p1 p2 k3 may be non-zero);
//  - ROS camera_info YAML (camera_calibration / camera_info_manager): image_width,
//    image_height, camera_matrix {rows: 3, cols: 3, data: [...]}, distortion_model
//    (plumb_bob, or rational_polynomial with zero extra terms), distortion_coefficients
//    {rows: 1, cols: N, data: [...]}.
// Errors are CalibrationError naming the file and the field.

#include <filesystem>
#include <string>

#include "visnav/geometry/camera_intrinsics.h"

namespace visnav::vision {

struct CameraCalibration {
  geometry::CameraIntrinsics intrinsics;
  std::string format;      ///< "opencv-yaml", "opencv-xml" or "ros-yaml"
  std::string cameraName;  ///< ROS camera_name when present
};

/// Reads either format (detected from the content). Throws CalibrationError.
CameraCalibration loadCameraCalibration(const std::filesystem::path& file);

}  // namespace visnav::vision
