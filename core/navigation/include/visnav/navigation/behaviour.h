#pragma once
// One reactive layer of the navigation architecture (thesis sec. 3.4, fig. 3.6; sec. 4.5):
// corridor centering, obstacle avoidance, turn-around, visual homing, door passing. Each runs on
// sensor data only (odometry, pan-tilt joints, the perception frame) and either claims the
// motors with a command and a reason, or stays passive. The SubsumptionArbiter lets the highest
// claiming layer through. Behaviours are plain C++ (no engine, no Qt); app/common adapts them to
// engine tasks.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "visnav/geometry/robot_pose.h"

namespace cv {
class Mat;
}

namespace visnav::vision {
struct PerceptionFrame;
}

namespace visnav::navigation {

/// What a behaviour sees in one step. Never ground truth.
struct BehaviourInput {
  double time = 0.0;             ///< s, clock time of the cycle
  geometry::RobotPose odometry;  ///< dead-reckoned pose (docs/frames.md)
  geometry::Twist2D velocity;    ///< measured base twist
  double pan = 0.0, tilt = 0.0;  ///< pan-tilt joints, rad (+ left, + up)
  /// Newest perception products (features, flow, ttc grid); null before the first frame.
  std::shared_ptr<const vision::PerceptionFrame> perception;
  /// Newest pan-tilt camera image (BGR8) and its frame number; null before the first grab.
  /// The docking behaviour detects its template in it.
  std::shared_ptr<const cv::Mat> panTiltImage;
  std::uint64_t panTiltSequence = 0;
  /// Newest omnidirectional camera image (BGR8) and its frame number; null before the first
  /// grab. Door passing detects the door posts in it (sec. 3.2).
  std::shared_ptr<const cv::Mat> omniImage;
  std::uint64_t omniSequence = 0;
};

/// Pan-tilt joint rates a behaviour asks for (gaze control), rad/s.
struct GazeRates {
  double pan = 0.0, tilt = 0.0;
};

/// Outcome of a behaviour that has a goal (homing, door passing).
enum class BehaviourProgress { Running, Done, Failed };

struct BehaviourOutput {
  /// True when this layer claims the motors (subsumes the layers below it).
  bool active = false;
  geometry::Twist2D twist;        ///< base command, before the engine's safety stage
  std::optional<GazeRates> gaze;  ///< pan-tilt command, when the layer drives the gaze
  std::string reason;             ///< why it acts or why not ("pillar ahead-left, ttc 2.1 s")
  BehaviourProgress progress = BehaviourProgress::Running;
  /// The layer is inside a manoeuvre that ends its edge itself (door passing between the door
  /// found and the robot through it): the mission ends the edge on this layer's Done, not when
  /// localization recognises the target node half-way through the doorway.
  bool holdsEdge = false;
};

class Behaviour {
 public:
  virtual ~Behaviour() = default;
  /// Short layer name shown in telemetry and the subsumption view ("obstacle avoidance").
  virtual std::string name() const = 0;
  /// One control step. Must return finite values; the arbiter refuses non-finite output.
  virtual BehaviourOutput step(const BehaviourInput& input) = 0;
  /// Forget memory (side-wall memory, filters) before a new edge or mission.
  virtual void reset() {}
};

}  // namespace visnav::navigation
