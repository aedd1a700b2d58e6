// Per-instance matching of door detections against the labels (bench/door_matching.h).

#include "door_matching.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace visnav::bench {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kMatchIou = 0.6;  // per-instance match: IoU of the post-to-post bearing intervals

}  // namespace

void DoorMatchCounts::add(const DoorMatchCounts& o) {
  images += o.images;
  labelled += o.labelled;
  detections += o.detections;
  truePositives += o.truePositives;
  falsePositives += o.falsePositives;
  falseNegatives += o.falseNegatives;
  ignored += o.ignored;
  imagesWithFalsePositive += o.imagesWithFalsePositive;
}

DoorInstanceMatch matchDoorInstances(const DoorImageLabels& labels,
                                     const std::vector<navigation::DoorDetection>& detections) {
  const auto diff = [](double a, double b) {
    return std::abs(std::remainder(a - b, 2 * std::numbers::pi));
  };
  DoorInstanceMatch m;
  m.detection.assign(detections.size(), DoorInstanceMatch::kFalse);
  m.labelMatched.assign(labels.doors.size(), false);
  std::vector<int> order(detections.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return detections[std::size_t(a)].confidence > detections[std::size_t(b)].confidence;
  });
  for (int di : order) {
    const auto& d = detections[std::size_t(di)];
    int best = -1;
    double bestIou = 0;
    for (std::size_t i = 0; i < labels.doors.size(); ++i) {
      const auto& l = labels.doors[i];
      if (!l.visible || m.labelMatched[i]) continue;
      const double iou = bearingIou(l, d);
      if (iou >= kMatchIou && iou > bestIou) {
        bestIou = iou;
        best = int(i);
      }
    }
    if (best >= 0) {
      m.labelMatched[std::size_t(best)] = true;
      m.detection[std::size_t(di)] = best;
      continue;
    }
    // Over a door that is in view but excused by the visibility rule: no error either way.
    const bool excused = std::any_of(labels.doors.begin(), labels.doors.end(), [&](const auto& l) {
      if (l.visible || !l.inView) return false;
      const double half =
          0.5 * std::remainder(l.bearingLeft - l.bearingRight, 2 * std::numbers::pi);
      return diff(d.bearing, l.bearingLeft - half) <= std::abs(half) + 2.5 * kDeg;
    });
    m.detection[std::size_t(di)] =
        excused ? DoorInstanceMatch::kExcused : DoorInstanceMatch::kFalse;
  }
  return m;
}

double bearingIou(const DoorLabel& l, const navigation::DoorDetection& d) {
  // Interval IoU of the two bearing intervals (left post to right post).
  const double lw = std::remainder(l.bearingLeft - l.bearingRight, 2 * std::numbers::pi);
  const double dl = std::remainder(d.bearingLeft - l.bearingRight, 2 * std::numbers::pi);
  const double dr = std::remainder(d.bearingRight - l.bearingRight, 2 * std::numbers::pi);
  const double overlap = std::max(0.0, std::min(lw, dl) - std::max(0.0, dr));
  const double uni = std::max(lw, dl) - std::min(0.0, dr);
  return uni > 0 ? overlap / uni : 0.0;
}

DoorMatchCounts matchDoors(const DoorImageLabels& labels,
                           const std::vector<navigation::DoorDetection>& detections) {
  const auto inst = matchDoorInstances(labels, detections);
  DoorMatchCounts m;
  m.images = 1;
  m.detections = int(detections.size());
  for (std::size_t i = 0; i < labels.doors.size(); ++i) {
    m.labelled += labels.doors[i].visible ? 1 : 0;
    if (labels.doors[i].visible && !inst.labelMatched[i]) ++m.falseNegatives;
  }
  for (int k : inst.detection) {
    if (k >= 0)
      ++m.truePositives;
    else if (k == DoorInstanceMatch::kExcused)
      ++m.ignored;
    else
      ++m.falsePositives;
  }
  m.imagesWithFalsePositive = m.falsePositives > 0 ? 1 : 0;
  return m;
}

}  // namespace visnav::bench
