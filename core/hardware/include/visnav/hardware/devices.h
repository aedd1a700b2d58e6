#pragma once
// Device interfaces of core/hardware. The engine calls them from guarded worker threads with a
// deadline each; an exception, a missed deadline or a non-finite value is a device fault.

#include <string>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/geometry/robot_pose.h"
#include "visnav/hardware/clock.h"
#include "visnav/hardware/frame.h"

namespace visnav::hardware {

class Device {
 public:
  virtual ~Device() = default;
  /// Stable name used in messages, telemetry and hardware profiles ("base", "pantilt", ...).
  virtual std::string name() const = 0;
};

/// Odometry of a mobile base: the pose integrated from its own wheel encoders (never ground
/// truth), the measured twist, and the bumper / collision flag.
struct Odometry {
  Time stamp{0};
  geometry::RobotPose pose;
  geometry::Twist2D twist;
  bool collision = false;
};

struct BaseLimits {
  double maxV = 0.5;          ///< m/s
  double maxOmega = 1.5;      ///< rad/s
  double maxWheelSpeed = 0.6; ///< m/s
  double maxWheelAccel = 1.0; ///< m/s^2
  double wheelBase = 0.33;    ///< m
};

class MobileBase : public Device {
 public:
  /// Command a twist to hold from time t on; the device applies its own wheel limits.
  virtual void setTwist(const geometry::Twist2D& cmd, Time t) = 0;
  virtual Odometry readOdometry(Time t) = 0;
  virtual BaseLimits limits() const = 0;
};

struct PanTiltState {
  Time stamp{0};
  double pan = 0.0;   ///< rad, positive turns the camera left (about +y, like theta)
  double tilt = 0.0;  ///< rad, positive looks up
};

struct PanTiltLimits {
  double minPan = -2.9, maxPan = 2.9;
  double minTilt = -0.5, maxTilt = 1.3;
  double maxPanRate = 1.5, maxTiltRate = 1.0;  ///< rad/s
};

class PanTilt : public Device {
 public:
  /// Command joint rates (rad/s) to hold from time t on; the device stops at its limits.
  virtual void setRates(double panRate, double tiltRate, Time t) = 0;
  virtual PanTiltState read(Time t) = 0;
  virtual PanTiltLimits limits() const = 0;
};

enum class CameraKind { Perspective, Omnidirectional };

class Camera : public Device {
 public:
  virtual CameraKind kind() const = 0;
  /// Intrinsics of a perspective camera (valid when kind() == Perspective).
  virtual geometry::CameraIntrinsics intrinsics() const = 0;
  /// Mirror model of an omni camera (valid when kind() == Omnidirectional).
  virtual geometry::ParabolicOmniModel omniModel() const = 0;
  /// The image at time t (the device's newest image at or before t for real cameras).
  virtual Frame grab(Time t) = 0;
};

}  // namespace visnav::hardware
