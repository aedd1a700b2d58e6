#pragma once
// Open-door verification of door passing (thesis sec. 3.2 c): "the open door state is verified
// from a sequence of images by extraction of the time to contact and the texture. A homogeneous
// texture indicates a closed door, whereas random texture implies an open door. A large time to
// contact guarantees safe traversal." While the robot creeps towards the door, facing it, the
// rotation-purged flow of the omni frontal view inside the opening (between the posts' azimuths)
// gives a time to contact per vector (radial flow from the focus of expansion); ttc times the
// measured speed is the depth of what is seen through the opening. A closed leaf is at the door
// plane; an open door shows the room behind it, metres further. An opening without texture (a
// painted leaf: too few flow vectors) is homogeneous: closed.

#include <string>
#include <vector>

namespace visnav::vision {
struct PerceptionFrame;
}

namespace visnav::navigation {

struct DoorOpeningSettings {
  int minVectorsPerFrame = 6;  ///< fewer vectors in the opening: this frame has no texture there
  int minFrames = 8;           ///< frames with texture needed for "open" / "closed (leaf)"
  int maxFrames = 20;          ///< after this many frames the verdict is taken from what was seen
  /// Depth (m) seen through the opening beyond the door plane that makes the door open.
  double openBeyond = 0.9;
  double minSpeed = 0.04;  ///< m/s: slower, the flow carries no depth
  /// A frame counts only while the motion is steady: the speed changed by at most this since
  /// the last frame (m/s) and the base turns slower than maxTurnRate (rad/s). The flow spans a
  /// baseline of past frames; just after the turn towards the door it read 0.79 m beyond the
  /// plane of open door 0 (seed 1008), and "closed" ended the mission.
  double steadySpeedChange = 0.01;
  double maxTurnRate = 0.1;
};

enum class DoorOpeningVerdict { Undecided, Open, Closed };

/// Evidence accumulated over frames; one instance per door passing attempt.
class DoorOpeningCheck {
 public:
  explicit DoorOpeningCheck(DoorOpeningSettings s = {}) : s_(s) {}

  /// One perception frame (new frames only). `leftBearing` / `rightBearing`: the opening's
  /// azimuths in the robot frame (rad, + left), already shrunk away from the posts;
  /// `doorDistance`: distance to the door plane along the heading (m); `speed`, `turnRate`:
  /// the measured forward speed (m/s) and turn rate (rad/s).
  /// Only vectors between the door's sill and lintel rows at `doorDistance` count (the floor in
  /// front of the door and the wall above it are no evidence): `cameraHeight` is the omni
  /// camera's height above the floor, `lintelHeight` the lintel's (m).
  void add(const vision::PerceptionFrame& frame, double leftBearing, double rightBearing,
           double doorDistance, double speed, double turnRate, double cameraHeight,
           double lintelHeight);

  DoorOpeningVerdict verdict() const;
  /// The verdict now, from whatever was seen (the robot ran out of room to creep): open only
  /// with textured frames showing depth beyond the door plane.
  DoorOpeningVerdict decideNow() const;
  /// "median depth 3.9 m beyond the door plane 1.3 m away over 9 frames" or why closed.
  std::string explain() const;
  int frames() const { return frames_; }
  void reset() { *this = DoorOpeningCheck(s_); }

 private:
  DoorOpeningSettings s_;
  int frames_ = 0, texturedFrames_ = 0;
  double lastSpeed_ = -1.0;     ///< the speed at the last frame (< 0: none yet)
  std::vector<double> beyond_;  ///< per textured frame: median depth beyond the door plane, m
};

}  // namespace visnav::navigation
