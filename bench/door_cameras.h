#pragma once
// Camera poses of the door set (bench/door_dataset.h), as sim::Simulation places them
// (docs/frames.md), and the azimuths and projections the labels are computed with. Private to
// bench/door_*.cpp.

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <opencv2/core/types.hpp>
#include <optional>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/geometry/robot_pose.h"
#include "visnav/sim/world.h"

namespace visnav::bench::door {

constexpr double kDeg = std::numbers::pi / 180.0;

inline Eigen::Vector2d v2(double x, double z) {
  return {x, z};
}

inline Eigen::Isometry3d panTiltPose(const sim::World& w, const geometry::RobotPose& pose,
                                     double pan, double tilt) {
  // As sim::Simulation::perspectiveCameraPose (docs/frames.md).
  Eigen::Isometry3d rMp = Eigen::Isometry3d::Identity();
  rMp.translate(Eigen::Vector3d(0.0, w.robot.panTiltHeight, w.robot.panTiltForward));
  rMp.rotate(Eigen::AngleAxisd(pan, Eigen::Vector3d::UnitY()));
  rMp.rotate(Eigen::AngleAxisd(-tilt, Eigen::Vector3d::UnitX()));
  const Eigen::Isometry3d pMc(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()));
  return geometry::toIsometry(pose) * rMp * pMc;
}

inline Eigen::Isometry3d omniPose(const sim::World& w, const geometry::RobotPose& pose) {
  Eigen::Isometry3d m = geometry::toIsometry(pose);
  m.translate(Eigen::Vector3d(0.0, w.robot.omniHeight, 0.0));
  return m;
}

/// Azimuth (robot frame, + left) of a floor point seen from camera centre c.
inline double azimuthFrom(const geometry::RobotPose& pose, const Eigen::Vector3d& c,
                          const Eigen::Vector2d& p) {
  const Eigen::Vector2d v = p - v2(c.x(), c.z());
  const Eigen::Vector2d fwd(std::sin(pose.theta), std::cos(pose.theta)),
      left(std::cos(pose.theta), -std::sin(pose.theta));
  return std::atan2(v.dot(left), v.dot(fwd));
}

inline std::optional<cv::Point2d> project(const Eigen::Isometry3d& wMc,
                                          const geometry::CameraIntrinsics& k,
                                          const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = wMc.inverse() * p;
  if (q.z() < 0.2) return std::nullopt;
  return cv::Point2d(k.fx * q.x() / q.z() + k.cx, k.fy * q.y() / q.z() + k.cy);
}

}  // namespace visnav::bench::door
