#pragma once
// What the simulator needs from a renderer. plugins/sim-osg implements it with one render
// thread that owns the scene graph; all methods are thread-safe and block until done.

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>
#include <stdexcept>
#include <string>

#include "visnav/geometry/camera_intrinsics.h"
#include "visnav/geometry/robot_pose.h"
#include "visnav/sim/world.h"

namespace visnav::sim {

struct RenderStats {
  double lastMs = 0.0;
  std::uint64_t frames = 0;
};

/// What the operator's 3D view draws besides the world.
struct SceneViewOptions {
  bool showRobot = true;
  bool showFrusta = true;      ///< the pan-tilt camera's viewing frustum and the omni ring
  double frustumDepth = 1.5;   ///< m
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
  /// Where the robot's pan-tilt camera is (wMc) and its intrinsics, for the frustum the 3D view
  /// draws. The simulated camera device updates it with every frame it grabs.
  virtual void setPanTiltCameraPose(const Eigen::Isometry3d& wMc,
                                    const geometry::CameraIntrinsics& k) {
    (void)wMc;
    (void)k;
  }
  /// The operator's 3D view: the scene seen from a free viewpoint wMv (OpenCV camera frame)
  /// with `view`'s size and focal length, BGR8. Renderers without a 3D view throw
  /// std::logic_error.
  virtual cv::Mat renderSceneView(const Eigen::Isometry3d& wMv, const geometry::CameraIntrinsics& view,
                                  const SceneViewOptions& options) {
    (void)wMv;
    (void)view;
    (void)options;
    throw std::logic_error("this renderer has no operator 3D view");
  }
  virtual RenderStats sceneViewStats() const { return {}; }
  /// Median-free running stats of the last render of each kind.
  virtual RenderStats perspectiveStats() const = 0;
  virtual RenderStats omniStats() const = 0;
};

}  // namespace visnav::sim
