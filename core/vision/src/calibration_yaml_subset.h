#pragma once
// The YAML that calibration files use, checked before OpenCV 4.6's YAML reader sees a file:
// that reader is untrusted code (fuzzing found inputs on which it never returns: an indented
// first line, "[&" after a "----" line, docs/safety.md). Calibration files (OpenCV FileStorage
// output, ROS camera_info) are block mappings of `key: value` lines, nested by indentation, with
// scalars, quoted strings, flow lists of scalars (which may run over several lines) and the
// `!!opencv-matrix` tag. Anything else (anchors, aliases, flow maps, block scalars, other tags,
// control characters, indentation that matches no enclosing level) is refused.

#include <optional>
#include <string>

namespace visnav::vision::detail {

/// nullopt when `text` keeps to that subset, else "line N: what is wrong".
std::optional<std::string> checkCalibrationYaml(const std::string& text);

}  // namespace visnav::vision::detail
