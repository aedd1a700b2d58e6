#pragma once
// Open-door verification of door passing (thesis sec. 3.2 c): "the open door state is verified
// from a sequence of images by extraction of the time to contact and the texture. A homogeneous
// texture indicates a closed door, whereas random texture implies an open door. A large time to
// contact guarantees safe traversal." While the robot creeps towards the door, facing it, the
// omni frontal view is tracked inside the opening (between the posts' azimuths, between sill and
// lintel) over a long baseline: corners of an anchor view are followed into the view `baseline`
// metres of odometry later, the rotation between the two purged with the odometry's heading
// change (eq. A.3-A.4). Radial flow about the focus of expansion then gives an inverse depth per
// corner. A closed leaf is at the door plane; an open door shows the room behind it, metres
// further. An opening without texture (a painted leaf: too few corners) is homogeneous: closed.
//
// The evidence is pooled over the baselines as normalised inverse depth rho = d / Z (d: distance
// to the door plane at the anchor): 1 on a closed leaf, d / (d + 2.5) for a wall 2.5 m behind the
// opening. Why not the pipeline's flow: at a creep of 0.25 m/s its 0.2 s baseline moves a corner
// in the opening by well under a pixel radially, and on door 0 only 1-9 of its vectors fell in
// the opening per frame; a wall beside the door, at the plane, read rho 0.57-0.71 in it (seeds
// 1005, 1012), so "open" and "closed" were within its noise. Here each steady frame is measured
// against the newest earlier view a baseline behind (a sliding window), with corners detected
// in the opening itself.

#include <deque>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/geometry/robot_pose.h"

namespace visnav::vision {
struct PerceptionFrame;
}

namespace visnav::navigation {

struct DoorOpeningSettings {
  /// m of odometry between an anchor view and the view tracked into: `baseline`, and at most
  /// `baselineShare` of the distance to the door (the image scale changes by about that share:
  /// more and the trackers' windows no longer match).
  double baseline = 0.25, baselineShare = 0.1;
  int minVectors = 40;   ///< corners in the opening, pooled over baselines, for a verdict
  int minBaselines = 5;  ///< baselines needed at least for "open" / "closed (leaf)"
  int maxFrames = 50;    ///< after this many steady frames the verdict is taken from what was seen
  /// Depth (m) seen through the opening beyond the door plane that makes the door open.
  double openBeyond = 0.9;
  double minSpeed = 0.04;  ///< m/s: slower, the robot is not creeping towards the door
  /// The creep must be steady: the speed changes by at most this between frames (m/s) and the
  /// base turns slower than maxTurnRate (rad/s); otherwise the anchor is dropped. Just after the
  /// turn towards the door the odometry's heading lags the view.
  double steadySpeedChange = 0.01;
  double maxTurnRate = 0.1;
  /// Estimate the sideways shift of a heading change the odometry missed from the flow itself
  /// (false: the negative control of test_door_opening_check).
  bool correctResidualYaw = true;
  int maxCorners = 400;  ///< corners tracked from the opening of the anchor view
  /// The corners' quality level (eq. 2.9), relative to the strongest corner of the whole view.
  double cornerQuality = 0.01;
};

enum class DoorOpeningVerdict { Undecided, Open, Closed };

/// Evidence accumulated over frames; one instance per door passing attempt.
class DoorOpeningCheck {
 public:
  explicit DoorOpeningCheck(DoorOpeningSettings s = {}) : s_(s) {}

  /// One perception frame (new frames only). `leftBearing` / `rightBearing`: the opening's
  /// azimuths in the robot frame (rad, + left), already shrunk away from the posts;
  /// `doorDistance`: distance to the door plane along the heading (m); `speed`, `turnRate`:
  /// the measured forward speed (m/s) and turn rate (rad/s); `odometry`: the dead-reckoned
  /// pose. Only corners between the door's sill and lintel rows at `doorDistance` count (the
  /// floor in front of the door and the wall above it are no evidence): `cameraHeight` is the
  /// omni camera's height above the floor, `lintelHeight` the lintel's (m).
  void add(const vision::PerceptionFrame& frame, double leftBearing, double rightBearing,
           double doorDistance, double speed, double turnRate, const geometry::RobotPose& odometry,
           double cameraHeight, double lintelHeight);

  DoorOpeningVerdict verdict() const;
  /// The verdict now, from whatever was seen (the robot ran out of room to creep): open only
  /// with texture in the opening showing depth beyond the door plane.
  DoorOpeningVerdict decideNow() const;
  /// "median depth 2.4 m beyond the door plane (rho 0.43 over 96 corners in 4 baselines)" or
  /// why closed.
  std::string explain() const;
  int frames() const { return frames_; }
  int baselines() const { return baselines_; }
  void reset() { *this = DoorOpeningCheck(s_); }

 private:
  struct Anchor {
    cv::Mat view;
    geometry::CameraIntrinsics k;
    geometry::RobotPose odometry;
    double doorDistance = 0.0;
    cv::Rect opening;  ///< between the posts and between sill and lintel in `view`
  };
  bool textured() const { return 2 * int(rho_.size()) >= s_.minVectors; }
  double medianDistance() const;
  void measure(const Anchor& a, const cv::Mat& view, const geometry::RobotPose& odometry);

  DoorOpeningSettings s_;
  int frames_ = 0, baselines_ = 0;
  double lastSpeed_ = -1.0;       ///< the speed at the last frame (< 0: none yet)
  std::deque<Anchor> anchors_;    ///< the last steady views, oldest first
  std::vector<double> rho_;       ///< per corner in the opening: d / Z, pooled over baselines
  std::vector<double> distance_;  ///< per baseline: d at its anchor, m
};

}  // namespace visnav::navigation
