#pragma once
// The files of the calibration tools (docs/calibration.md), JSON:
//  - pose pairs for hand-eye: {"pairs": [{"bMt": POSE, "cMo": POSE}, ...]};
//  - extrinsics (the hand-eye result): {"format": "visnav-extrinsics", "parent_frame",
//    "child_frame", "transform": POSE, ...};
// POSE = {"translation": [x, y, z] (metres), "quaternion": [x, y, z, w]} or
//        {"matrix": [[4 x 4 rows]]} (a homogeneous transform, rotation orthonormal).
// Errors are CalibrationFileError naming the file and the field.

#include <Eigen/Geometry>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "visnav/calibration/hand_eye.h"

namespace visnav::calibration {

class CalibrationFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::vector<PosePair> loadPosePairs(const std::filesystem::path& file);

struct Extrinsics {
  std::string parentFrame = "tool0";
  std::string childFrame = "camera_link";
  Eigen::Isometry3d parentMchild = Eigen::Isometry3d::Identity();
};

/// The extrinsics file of a hand-eye result (also names the method, pair count and residual),
/// written atomically (temporary file, then rename).
void writeExtrinsics(const std::filesystem::path& file, const Extrinsics& e,
                     const HandEyeResult& result);
Extrinsics loadExtrinsics(const std::filesystem::path& file);

/// The ROS 2 command publishing the transform (tf2_ros static_transform_publisher).
std::string staticTransformCommand(const Extrinsics& e);

}  // namespace visnav::calibration
