#pragma once
// Door localization and tracking (thesis sec. 3.2 b, fig. 3.4): an Extended Kalman Filter on
// odometry with bearing-only measurements of the two door posts. The state is the robot's pose
// in the door frame D plus the door's width: s = [x_R, z_R, theta_R, w].
//
// Door frame D: origin at the door centre on the floor, x_D from the right post to the left
// post as the robot sees them, z_D its normal pointing away from the robot (the robot starts on
// the z_D < 0 side), heading theta in the sense of docs/frames.md. The posts sit at
// (+w/2, 0) (left) and (-w/2, 0) (right). Prediction: the odometry motion model (the relative
// motion between consecutive odometry poses, thesis ref. [147]); update: the azimuths of both
// posts in the robot frame (from the heading towards the left, like the omni azimuth). Two
// detections from different viewpoints initialise state and covariance by triangulation.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "visnav/geometry/robot_pose.h"

namespace visnav::navigation {

/// One door seen once: azimuths (rad, robot frame, + left) of its left and right post.
struct DoorBearings {
  double left = 0.0, right = 0.0;
};

struct DoorEkfOptions {
  double bearingSigma = 0.006;         ///< rad, per post azimuth (about 1.2 omni pixels)
  double translationSigmaPerM = 0.02;  ///< odometry: sigma of distance per metre travelled
  double rotationSigmaPerRad = 0.02;   ///< odometry: sigma of heading per radian turned
  double rotationSigmaPerM = 0.01;     ///< odometry: heading drift per metre travelled
  /// Triangulation needs this much parallax (rad) on both posts between the two detections.
  double minParallax = 0.15;
  /// A triangulated width outside this range (m) is no door: keep waiting for a better pair.
  double minWidth = 0.5, maxWidth = 2.4;
  /// Updates whose normalised innovation squared exceeds this gate are rejected (chi^2, 2 dof,
  /// 99.9 %).
  double innovationGate = 13.8;
};

/// The filter's belief about the robot relative to the door.
struct DoorEstimate {
  geometry::RobotPose robotInDoor;  ///< x_R, z_R, theta_R in D
  double width = 0.0;               ///< m
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();
  /// The door centre and the door normal z_D in the odometry frame, for the current odometry.
  Eigen::Vector2d centreInOdometry{0, 0};
  Eigen::Vector2d normalInOdometry{0, 1};
};

class DoorEkf {
 public:
  explicit DoorEkf(DoorEkfOptions options = {});

  /// Feed one odometry pose and optionally a detection made at that pose. Before the filter is
  /// initialised, detections are kept until a second one with enough parallax triangulates the
  /// door; afterwards every call predicts with the odometry increment and updates with the
  /// detection, if any. Returns false when a detection was rejected (gate, no parallax yet).
  bool step(const geometry::RobotPose& odometry, const std::optional<DoorBearings>& detection);

  bool initialised() const { return initialised_; }
  /// Why the last step did not initialise or rejected its detection ("" otherwise).
  const std::string& lastRejection() const { return rejection_; }
  /// Normalised innovation squared of the last update (0 before the first).
  double lastNis() const { return nis_; }
  int updates() const { return updates_; }
  int rejectedUpdates() const { return rejected_; }
  /// The estimate; std::nullopt before initialisation.
  std::optional<DoorEstimate> estimate() const;
  void reset();

 private:
  void predict(const geometry::RobotPose& odometry);
  bool update(const DoorBearings& z);
  bool initialise(const geometry::RobotPose& odometry, const DoorBearings& z);

  DoorEkfOptions o_;
  bool initialised_ = false;
  std::optional<std::pair<geometry::RobotPose, DoorBearings>> first_;
  geometry::RobotPose lastOdometry_;
  Eigen::Vector4d s_ = Eigen::Vector4d::Zero();
  Eigen::Matrix4d p_ = Eigen::Matrix4d::Zero();
  std::string rejection_;
  double nis_ = 0.0;
  int updates_ = 0, rejected_ = 0;
};

/// Azimuths of the two posts seen from a robot pose in the door frame (the measurement model).
DoorBearings predictDoorBearings(const geometry::RobotPose& robotInDoor, double width);

}  // namespace visnav::navigation
