#pragma once
// The labelled door-detection data set (issue 7, "Door detection"; docs/navigation.md "Doors"):
// layouts (door_layout.h), random robot poses, images rendered from the omni and pan-tilt
// cameras, labels computed from the world geometry with the visibility rule (door_labels.h),
// per-instance matching of detections (door_matching.h) and the errors classified. Sources: one
// concept each — door_layouts.cpp, door_visibility.cpp, door_matching.cpp, door_set.cpp (the
// run), door_dataset_failures.cpp, door_dump.cpp.

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "door_labels.h"
#include "door_layout.h"
#include "door_matching.h"
#include "visnav/navigation/door_detector.h"

namespace visnav::bench {

struct DoorSetOptions {
  int posesPerLayout = 90;  ///< each pose renders one omni and one pan-tilt image
  std::uint64_t seed = 1;
  navigation::DoorDetectorOptions detector;
  double omniMaxRange = navigation::OmniDoorDetector::Options{}.maxRange;
  std::filesystem::path dumpDir;  ///< if set: images with a false positive or negative, drawn
};

/// One error of the set, classified (bench/door_dataset_failures.cpp).
struct DoorFailure {
  std::string layout, camera;
  int pose = 0;
  bool falsePositive = false;  ///< else a missed visible door
  /// What caused it: a miss names the door's kind ("double", "wood", "painted", "wall-coloured
  /// leaf", + " open"); a false positive names what its posts enclose ("poster", "shelf",
  /// "pillar", "part of a door", "door and neighbour", "room through a doorway", "wall").
  std::string cls;
  std::string detail;  ///< a miss: whether a detection overlapped (mislocalised) or none
  double range = 0, angularWidthDeg = 0, obliqueDeg = 0;  ///< the door's (miss) or detection's
  bool footVisible = false, isDouble = false;             ///< the detection's (false positive)
};

struct DoorSetResult {
  DoorMatchCounts omni, panTilt, all;
  std::vector<DoorFailure> failures;
  std::vector<std::pair<std::string, DoorMatchCounts>> perLayout;
  DoorMatchCounts heldOut, tuning;
  double detectMsOmni = 0, detectMsPanTilt = 0;  ///< mean per image
};

/// Classifies the errors of one image (matching as matchDoors).
std::vector<DoorFailure> classifyDoorFailures(
    const DoorLayout& layout, DoorCamera camera, const geometry::RobotPose& pose,
    const DoorImageLabels& labels, const std::vector<navigation::DoorDetection>& detections);

/// Renders and evaluates the set over `layouts`.
DoorSetResult runDoorSet(const std::vector<DoorLayout>& layouts, const DoorSetOptions& options);

}  // namespace visnav::bench
