#pragma once
// An omnidirectional camera's mirror as a camera plugin's settings give it ("mirror": {size, h,
// min_elevation_deg, max_elevation_deg, centre}; docs/calibration.md). One parser and one crop
// for every plugin that delivers omni images (opencv-camera, rosbridge).

#include <array>
#include <nlohmann/json_fwd.hpp>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>

#include "visnav/geometry/camera_intrinsics.h"

namespace visnav::hardware {

struct OmniMirror {
  geometry::ParabolicOmniModel model;  ///< size, h, elevation range
  /// The mirror disc's centre in the camera's full image, pixels (`visnav-cli calibrate mirror`
  /// measures it). Set: every frame is cropped to the model's size x size square around it.
  std::optional<std::array<double, 2>> centre;

  /// A full camera frame as the omni model's square image: the size x size window around
  /// `centre` (black where it leaves the frame); the frame itself when no centre is set.
  cv::Mat centred(const cv::Mat& frame) const;
};

/// The "mirror" object at `path` ("settings.mirror"), over the defaults in `mirror`. Throws
/// std::invalid_argument "<path>.<key>: what is wrong" on an unknown key or a bad value.
OmniMirror parseOmniMirror(const nlohmann::json& m, const std::string& path,
                           OmniMirror mirror = {});

}  // namespace visnav::hardware
