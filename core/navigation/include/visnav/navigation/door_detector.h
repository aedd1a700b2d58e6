#pragma once
// Door detection (thesis sec. 3.2 a, fig. 3.4, after [121] and the door frame patterns of
// [103]): image processing (edges, thin linked edge chains, gap bridging, pruning of short
// chains), line processing (chains split into straight segments, vertical and horizontal
// segments selected and collinear vertical segments merged), and door frame recognition
// (pairs of vertical posts joined by a top segment, matched against a single and a double door
// frame pattern). Works on level perspective images: the pan-tilt image, or views reconstructed
// from the omni image (OmniDoorDetector). Model knowledge: the camera's height above the floor
// and its pitch (robot geometry, never ground truth) and the door frame's size ranges.

#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "visnav/geometry/camera_intrinsics.h"

namespace visnav::navigation {

/// Where a perspective image looks from: intrinsics, height above the floor, pitch (rad, + up)
/// and the azimuth of its optical axis in the robot frame (rad, + left; the pan angle).
struct LevelCamera {
  geometry::CameraIntrinsics k;
  double height = 1.1;
  double pitch = 0.0;
  double yaw = 0.0;
};

/// Door frame pattern: the sizes a door may have, and the detector's thresholds.
struct DoorDetectorOptions {
  double cannyLow = 30, cannyHigh = 80;
  double lineTolerancePx = 1.0;  ///< Douglas-Peucker tolerance splitting chains into segments
  int minSegmentPx = 8;          ///< shorter segments are pruned
  double verticalToleranceDeg = 5.0;
  double mergeGapPx = 12;  ///< gap bridging between collinear vertical segments
  double mergeOffsetPx = 3.0;
  int minPostPx = 24;             ///< a post line must span at least this many pixels
  double minPostCoverage = 0.65;  ///< fraction of a post line's span backed by edge segments
  double minTopHeight = 1.9, maxTopHeight = 2.25;  ///< lintel height above the floor, m
  double assumedTopHeight = 2.06;  ///< used for the range when the post's foot is out of view
  double minSingleWidth = 0.65, maxSingleWidth = 1.1;  ///< m, simple door frame
  double minDoubleWidth = 1.35, maxDoubleWidth = 2.1;  ///< m, double door frame
  double minTopSupport = 0.75;  ///< fraction of the top segment backed by edge pixels
  /// A sloped lintel (its ends > minLintelSlopePx rows apart) that fails minTopSupport on the
  /// line through the posts' tops is searched with each end moved by up to lintelSweep of the
  /// shorter post's span (3 px .. lintelSweepMaxPx); it needs minSweptTopSupport there.
  double minLintelSlopePx = 4, lintelSweep = 0.06, lintelSweepMaxPx = 16;
  double minSweptTopSupport = 0.9;
  double maxRange = 7.0;       ///< m
  double minSeparationPx = 8;  ///< posts closer than this are no door frame
  double maxObliqueDeg = 72;   ///< door normal against the line of sight
  /// A door post ends at the lintel (the wall above a frame is plain): at most this fraction of
  /// the rows above a post's top (a quarter of the frame's image height, at least 6 px) may
  /// carry an edge pixel within a column of the post (pillar and shelf edges, room corners).
  double maxPostExtension = 0.3;
};

/// One door frame found in one image.
struct DoorDetection {
  std::string view;                          ///< "pan-tilt" or the omni view's name
  double uLeft = 0, uRight = 0;              ///< image columns of the left and right post
  double vTop = 0;                           ///< image row of the top segment (mean of both ends)
  double vBottomLeft = 0, vBottomRight = 0;  ///< lowest rows of the posts
  bool footVisible = false;                  ///< both posts reach the floor inside the image
  double bearingLeft = 0, bearingRight = 0;  ///< azimuths in the robot frame, rad, + left
  double bearing = 0;                        ///< of the door centre
  double range = 0;       ///< estimated horizontal distance to the door centre, m
  double width = 0;       ///< estimated width, m
  bool isDouble = false;  ///< matched the double door frame pattern
  double confidence = 0;  ///< 0..1
};

/// Detects door frames in a perspective image (BGR8 or grey). `valid` (optional, CV_8UC1,
/// same size) marks pixels that carry image content: edges along its border are ignored and a
/// post that reaches it counts as cut off there.
std::vector<DoorDetection> detectDoors(const cv::Mat& image, const LevelCamera& camera,
                                       const DoorDetectorOptions& options = {},
                                       const cv::Mat& valid = {});

/// Door detection in the omni image: the image is reconstructed into `views` level perspective
/// views all around (sec. 3.3.2's reconstruction, with a wider vertical opening), each searched
/// with detectDoors; detections of the same door in overlapping views are merged.
class OmniDoorDetector {
 public:
  struct Options {
    int views = 12;            ///< evenly spaced in azimuth
    double openingDeg = 80.0;  ///< horizontal opening of each view (overlap: doors at edges)
    cv::Size size{320, 272};
    double mergeDeg = 3.0;  ///< same door when both posts agree within this
    /// Farthest door reported, m (caps detector.maxRange): beyond it a door is < 9 deg wide in
    /// the 4 px/deg views and its posts' feet are too close to the horizon to range them.
    double maxRange = 5.5;
    DoorDetectorOptions detector;
  };
  OmniDoorDetector(const geometry::ParabolicOmniModel& model, double omniHeight);
  OmniDoorDetector(const geometry::ParabolicOmniModel& model, double omniHeight, Options options);
  ~OmniDoorDetector();
  OmniDoorDetector(OmniDoorDetector&&) noexcept;
  OmniDoorDetector& operator=(OmniDoorDetector&&) noexcept;

  std::vector<DoorDetection> detect(const cv::Mat& omni) const;
  const Options& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace visnav::navigation
