#pragma once
// What the simulator needs from a renderer. plugins/sim-osg implements it with one render
// thread that owns the scene graph; all methods are thread-safe and block until done.

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>
#include <string>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/geometry/robot_pose.h"
#include "visnav/sim/world.h"

namespace visnav::sim {

struct RenderStats {
  double lastMs = 0.0;
  std::uint64_t frames = 0;
};

class RenderBackend {
 public:
  virtual ~RenderBackend() = default;
  /// Which GL platform was picked at run time, e.g. "EGL surfaceless (Mesa llvmpipe)".
  virtual std::string platform() const = 0;
  /// Perspective image (BGR8, k.width x k.height) seen by a camera at wMc (OpenCV camera frame:
  /// x right, y down, z forward), with k's distortion applied.
  virtual cv::Mat renderPerspective(const Eigen::Isometry3d& wMc,
                                    const geometry::CameraIntrinsics& k) = 0;
  /// Omnidirectional image (BGR8, model.size square) from the single viewpoint wMo (its y axis
  /// is the mirror axis, pointing up; its z axis is azimuth 0 = the robot's heading).
  virtual cv::Mat renderOmni(const Eigen::Isometry3d& wMo,
                             const geometry::ParabolicOmniModel& model) = 0;
  /// Update a light (index into World::lights) at run time.
  virtual void setLight(std::size_t index, const Light& light) = 0;
  /// Where the robot body is drawn (for the operator's 3D view; cameras never see it).
  virtual void setRobotPose(const geometry::RobotPose& wMr) = 0;
  /// Median-free running stats of the last render of each kind.
  virtual RenderStats perspectiveStats() const = 0;
  virtual RenderStats omniStats() const = 0;
};

}  // namespace visnav::sim
