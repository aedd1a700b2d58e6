#pragma once
// A drive script: timed twist (and pan-tilt rate) segments that the demo, tests and benchmarks
// replay as teleoperation. Format in docs/drive-script.md.

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "visnav/geometry/robot_pose.h"

namespace visnav::engine {

struct DriveSegment {
  double duration = 0.0;  ///< s
  geometry::Twist2D twist;
  double panRate = 0.0, tiltRate = 0.0;  ///< rad/s
};

class DriveScriptError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct DriveScript {
  std::vector<DriveSegment> segments;

  /// Throws DriveScriptError naming the file and the field.
  static DriveScript load(const std::filesystem::path& file);
  static DriveScript parse(const std::string& json, const std::string& sourceName);

  double duration() const;
  /// The segment active at t seconds after the start, or nullopt once the script has ended.
  std::optional<DriveSegment> at(double t) const;
};

}  // namespace visnav::engine
