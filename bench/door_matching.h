#pragma once
// Per-instance matching of door detections against an image's labels, and the counts the rates
// come from.

#include <vector>

#include "door_labels.h"
#include "visnav/navigation/door_detector.h"

namespace visnav::bench {

struct DoorMatchCounts {
  int images = 0, labelled = 0, detections = 0, truePositives = 0, falsePositives = 0,
      falseNegatives = 0, ignored = 0, imagesWithFalsePositive = 0;
  void add(const DoorMatchCounts& o);
  /// False positives among the scored detections (those not excused by the visibility rule).
  double fpRate() const {
    return truePositives + falsePositives
               ? double(falsePositives) / (truePositives + falsePositives)
               : 0.0;
  }
  double fnRate() const { return labelled ? double(falseNegatives) / labelled : 0.0; }
};

/// Per-instance matching: a detection matches a visible label when both posts agree within
/// max(2.5 deg, 15 % of the door's angular width); unmatched detections over an in-view but
/// not visible door are ignored, all others are false positives.
DoorMatchCounts matchDoors(const DoorImageLabels& labels,
                           const std::vector<navigation::DoorDetection>& detections);

/// The same matching per instance: for each detection the index of the label it matches,
/// kExcused or kFalse; for each label whether a detection matched it.
struct DoorInstanceMatch {
  static constexpr int kExcused = -1, kFalse = -2;
  std::vector<int> detection;
  std::vector<bool> labelMatched;
};
DoorInstanceMatch matchDoorInstances(const DoorImageLabels& labels,
                                     const std::vector<navigation::DoorDetection>& detections);
/// IoU of the post-to-post bearing intervals of a label and a detection.
double bearingIou(const DoorLabel& label, const navigation::DoorDetection& detection);

}  // namespace visnav::bench
