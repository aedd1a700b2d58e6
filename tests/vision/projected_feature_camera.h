#pragma once
// "Projected-feature camera" for statistics without rendering: 3D points projected through a
// pinhole with seeded pixel noise, and the flow they produce between two camera poses.

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/vision/optical_flow.h"

namespace visnav::testing {

/// Points on a fronto-parallel wall z = depth (camera frame) filling the view.
inline std::vector<Eigen::Vector3d> wallPoints(const geometry::CameraIntrinsics& k, double depth,
                                               int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, k.width - 1), v(0, k.height - 1);
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < n; ++i)
    p.emplace_back((u(rng) - k.cx) / k.fx * depth, (v(rng) - k.cy) / k.fy * depth, depth);
  return p;
}

/// Flow of static points (given in the OLD camera frame) when the camera moves by
/// newMold (new-camera-from-old-camera transform); pixel noise sigma on both ends.
inline vision::FlowField projectedFlow(const std::vector<Eigen::Vector3d>& pointsOld,
                                       const geometry::CameraIntrinsics& k,
                                       const Eigen::Isometry3d& newMold, double dt, double noisePx,
                                       std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, noisePx);
  vision::FlowField f;
  f.dt = dt;
  for (const auto& p : pointsOld) {
    const Eigen::Vector3d q = newMold * p;
    if (p.z() <= 0.05 || q.z() <= 0.05) continue;
    const cv::Point2f a(float(k.fx * p.x() / p.z() + k.cx + noise(rng)),
                        float(k.fy * p.y() / p.z() + k.cy + noise(rng)));
    const cv::Point2f b(float(k.fx * q.x() / q.z() + k.cx + noise(rng)),
                        float(k.fy * q.y() / q.z() + k.cy + noise(rng)));
    if (a.x < 0 || a.y < 0 || a.x > k.width - 1 || a.y > k.height - 1) continue;
    if (b.x < 0 || b.y < 0 || b.x > k.width - 1 || b.y > k.height - 1) continue;
    f.vectors.push_back({a, b});
  }
  return f;
}

/// newMold of a camera that moved forward by dz along its own z and turned by yaw about up
/// (a level camera on a robot: up = -y).
inline Eigen::Isometry3d forwardAndYaw(double dz, double yaw) {
  Eigen::Isometry3d oldMnew = Eigen::Isometry3d::Identity();
  oldMnew.translation() = Eigen::Vector3d(0, 0, dz);
  oldMnew.linear() = Eigen::AngleAxisd(yaw, -Eigen::Vector3d::UnitY()).toRotationMatrix();
  return oldMnew.inverse();
}

}  // namespace visnav::testing
